"""A sun lamp (parallel light) at an angle, casting the shadows of three columns."""
import bpy


def build(kit):
    kit.clear_scene()
    stone = kit.material("Stone", (0.7, 0.7, 0.75), specular=0.2)
    for i, x in enumerate((-2.0, 0.0, 2.0)):
        bpy.ops.mesh.primitive_cylinder_add(radius=0.4, depth=2.0 + i, location=(x, 0.0, 1.0 + i / 2))
        kit.assign(bpy.context.active_object, stone)
    kit.add_floor()
    kit.add_light('SUN', (0.0, 0.0, 10.0), rotation=(40.0, 10.0, 30.0))
    kit.point_camera((0.0, -9.0, 5.0), (0.0, 0.0, 1.0))
