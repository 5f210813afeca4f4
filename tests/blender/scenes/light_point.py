"""A point light with Blender's inverse-square falloff over a sphere and a floor."""
import bpy


def build(kit):
    kit.clear_scene()
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1.0, location=(0.0, 0.0, 1.0))
    bpy.ops.object.shade_smooth()
    kit.assign(bpy.context.active_object, kit.material("Ball", (0.9, 0.7, 0.3)))
    kit.add_floor()
    kit.add_light('POINT', (3.0, -2.0, 4.0), color=(1.0, 0.95, 0.85))
    kit.point_camera((6.0, -6.0, 4.0), (0.0, 0.0, 0.8))
