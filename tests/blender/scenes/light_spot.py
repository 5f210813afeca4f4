"""A spot lamp with a soft edge (spot_blend) lighting a cube on the floor."""
import bpy
import math


def build(kit):
    kit.clear_scene()
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0.0, 0.0, 0.5))
    kit.assign(bpy.context.active_object, kit.material("Box", (0.3, 0.5, 0.9)))
    kit.add_floor()
    spot = kit.add_light('SPOT', (2.0, -2.0, 5.0), rotation=(30.0, 0.0, 45.0))
    spot.data.spot_size = math.radians(50.0)
    spot.data.spot_blend = 0.3
    kit.point_camera((5.0, -7.0, 5.0), (0.0, 0.0, 0.5))
