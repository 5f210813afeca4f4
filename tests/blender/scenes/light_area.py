"""A rectangular area lamp with a size and 4x3 shadow samples: soft shadows."""
import bpy


def build(kit):
    kit.clear_scene()
    bpy.ops.mesh.primitive_ico_sphere_add(radius=0.8, subdivisions=2, location=(0.0, 0.0, 0.8))
    kit.assign(bpy.context.active_object, kit.material("Ico", (0.8, 0.8, 0.8)))
    kit.add_floor()
    area = kit.add_light('AREA', (1.0, -1.0, 4.0), rotation=(15.0, 0.0, 0.0))
    area.data.shape = 'RECTANGLE'
    area.data.size = 2.0
    area.data.size_y = 1.0
    area.data.pov.shadow_ray_samples_x = 4
    area.data.pov.shadow_ray_samples_y = 3
    kit.point_camera((4.0, -6.0, 4.0), (0.0, 0.0, 0.5))
