"""A camera with depth of field: focused on the middle of three cubes (focus distance, f-stop)."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    colors = ((0.8, 0.2, 0.2), (0.9, 0.9, 0.9), (0.2, 0.3, 0.8))
    for i, c in enumerate(colors):
        bpy.ops.mesh.primitive_cube_add(size=1.0, location=(-1.5 + 1.5 * i, -2.0 + 3.0 * i, 0.5))
        kit.assign(bpy.context.active_object, kit.material("Cube%d" % i, c))
    kit.add_floor()
    cam = kit.point_camera((0.0, -7.0, 2.0), (0.0, 1.0, 0.5))
    cam.data.dof.use_dof = True
    cam.data.dof.focus_distance = 8.1
    cam.data.dof.aperture_fstop = 0.5
