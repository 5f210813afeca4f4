"""A text object (Blender's built-in font), extruded and bevelled: exported as a mesh."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    bpy.ops.object.text_add(location=(-2.2, 0.0, 0.0), rotation=(1.2, 0.0, 0.0))
    text = bpy.context.active_object
    text.data.body = "POV"
    text.data.size = 2.0
    text.data.extrude = 0.2
    text.data.bevel_depth = 0.03
    text.data.resolution_u = 4
    kit.assign(text, kit.material("Letters", (0.9, 0.4, 0.1), specular=0.6))
    kit.add_floor()
    kit.point_camera((1.0, -8.0, 3.0), (0.0, 0.0, 0.9))
