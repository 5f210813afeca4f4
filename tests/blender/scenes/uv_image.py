"""An image texture through a UV map: a checker image (made here) on the default cube's UVs."""
import os

import bpy


def checker_image(path, size=32, squares=4):
    img = bpy.data.images.new("Checker", width=size, height=size, alpha=False)
    pixels = []
    for y in range(size):
        for x in range(size):
            dark = ((x * squares // size) + (y * squares // size)) % 2
            r, g, b = (0.1, 0.2, 0.6) if dark else (0.95, 0.85, 0.3)
            if x < size // 8 and y < size // 8:
                r, g, b = (0.9, 0.1, 0.1)  # marks the image's corner (orientation)
            pixels += [r, g, b, 1.0]
    img.pixels = pixels
    img.filepath_raw = path
    img.file_format = 'PNG'
    img.save()
    return img


def build(kit):
    kit.clear_scene(keep_light=True)
    bpy.ops.mesh.primitive_cube_add(size=2.0, location=(0.0, 0.0, 1.0), rotation=(0.0, 0.0, 0.4))
    cube = bpy.context.active_object
    mat = kit.material("Checkered", (0.8, 0.8, 0.8), specular=0.2)
    image = checker_image(os.path.join(kit.out_dir, "uv_image_checker.png"))
    tex = bpy.data.textures.new("CheckerTex", type='IMAGE')
    tex.image = image
    slot = mat.pov_texture_slots.add()
    slot.texture = tex.name
    slot.texture_coords = 'UV'
    slot.use_map_color_diffuse = True
    kit.assign(cube, mat)
    kit.add_floor()
    kit.point_camera((5.0, -6.0, 4.5), (0.0, 0.0, 0.9))
