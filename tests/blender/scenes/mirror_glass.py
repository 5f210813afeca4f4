"""Raytraced mirror and raytraced transparency (glass with an index of refraction)."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    mirror = kit.material("Mirror", (0.9, 0.9, 0.9), specular=0.8, hardness=200, mirror=0.8)
    glass = kit.material("Glass", (0.9, 1.0, 0.95), specular=0.9, hardness=300, alpha=0.1, ior=1.45)
    red = kit.material("RedPaint", (0.8, 0.15, 0.1))

    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.9, location=(-1.2, 0.0, 0.9))
    bpy.ops.object.shade_smooth()
    kit.assign(bpy.context.active_object, mirror)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.8, location=(1.0, -0.6, 0.8))
    bpy.ops.object.shade_smooth()
    kit.assign(bpy.context.active_object, glass)
    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(1.6, 1.6, 0.4))
    kit.assign(bpy.context.active_object, red)
    kit.add_floor(mat=kit.material("Tiles", (0.5, 0.55, 0.6), specular=0.1))
    kit.point_camera((4.5, -6.5, 3.5), (0.0, 0.0, 0.7))
