"""Metaballs: four balls of one metaball object (one POV-Ray blob), one of them negative."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    bpy.ops.object.metaball_add(type='BALL', radius=1.0, location=(0.0, 0.0, 1.0))
    meta = bpy.context.active_object
    mb = meta.data
    e = mb.elements.new()
    e.co = (1.1, 0.0, 0.2)
    e.radius = 0.8
    e = mb.elements.new()
    e.co = (-0.9, 0.3, -0.2)
    e.radius = 0.7
    e = mb.elements.new()
    e.co = (0.0, -0.8, 0.6)
    e.radius = 0.4
    e.use_negative = True
    # No material: Blender 3.4's exporter fails on a metaball with a material (a NameError in
    # its model_meta_topology.py), so the blob gets the exporter's own default white.
    kit.add_floor()
    kit.point_camera((4.0, -6.0, 4.0), (0.0, 0.0, 1.0))
