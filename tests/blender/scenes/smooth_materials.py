"""Subdivided, smooth-shaded meshes with several materials on one mesh (material slots)."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    red = kit.material("Red", (0.8, 0.1, 0.1), specular=0.6, hardness=80)
    green = kit.material("Green", (0.1, 0.7, 0.2), specular=0.2, hardness=20)
    blue = kit.material("Blue", (0.15, 0.25, 0.9), specular=0.9, hardness=200)

    bpy.ops.mesh.primitive_monkey_add(location=(-1.3, 0.0, 1.0), rotation=(0.0, 0.0, 0.6))
    monkey = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    mod = monkey.modifiers.new("Subdivision", 'SUBSURF')
    mod.levels = mod.render_levels = 1
    kit.assign(monkey, red, green, blue)
    for i, poly in enumerate(monkey.data.polygons):
        poly.material_index = (i // 40) % 3

    bpy.ops.mesh.primitive_cube_add(size=1.4, location=(1.4, 0.3, 0.8))
    blob = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    mod = blob.modifiers.new("Subdivision", 'SUBSURF')
    mod.levels = mod.render_levels = 2
    kit.assign(blob, blue, red)
    for poly in blob.data.polygons:
        poly.material_index = 1 if poly.normal.z > 0.5 else 0

    kit.add_floor()
    kit.point_camera((5.0, -6.0, 4.0), (0.0, 0.0, 0.8))
