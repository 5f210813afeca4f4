"""Helpers the Blender test scenes share: what a user does in Blender's interface, as Python.

Every scene module in scenes/ defines build(kit) and builds its scene in the current (factory
startup) Blender file; export_scenes.py calls it and then runs the POV-Ray exporter add-on.
"""
import math

import bpy


def clear_scene(keep_camera=True, keep_light=False):
    """Delete the startup objects (the cube, and the light unless keep_light)."""
    for ob in list(bpy.data.objects):
        if ob.type == 'CAMERA' and keep_camera:
            continue
        if ob.type == 'LIGHT' and keep_light:
            continue
        bpy.data.objects.remove(ob, do_unlink=True)


def material(name, color, specular=0.5, hardness=50, mirror=0.0, alpha=1.0, ior=1.0,
             ambient=1.0, diffuse=0.8):
    """A node-less material set up in the add-on's material panels (Blender Internal style).

    mirror > 0 turns the raytraced mirror on with that amount; alpha < 1 turns raytraced
    transparency on with that alpha and the index of refraction ior.
    """
    m = bpy.data.materials.new(name)
    m.use_nodes = False
    m.diffuse_color = (color[0], color[1], color[2], 1.0)
    m.pov.diffuse_color = color
    m.pov.diffuse_intensity = diffuse
    m.pov.specular_intensity = specular
    m.pov.specular_hardness = hardness
    m.pov.ambient = ambient
    if mirror > 0.0:
        m.pov_raytrace_mirror.use = True
        m.pov_raytrace_mirror.reflect_factor = mirror
        m.pov.mirror_color = (mirror, mirror, mirror)
    if alpha < 1.0:
        m.pov.use_transparency = True
        m.pov.transparency_method = 'RAYTRACE'
        m.pov.alpha = alpha
        m.pov_raytrace_transparency.ior = ior
    return m


def assign(ob, *materials):
    for m in materials:
        ob.data.materials.append(m)


def add_floor(size=20.0, z=0.0, mat=None):
    bpy.ops.mesh.primitive_plane_add(size=size, location=(0.0, 0.0, z))
    floor = bpy.context.active_object
    floor.name = "Floor"
    assign(floor, mat or material("FloorMat", (0.6, 0.6, 0.55), specular=0.1))
    return floor


def point_camera(location, target=(0.0, 0.0, 0.0), lens=50.0):
    """Put the scene camera at location, aimed at target (a Track To constraint, applied)."""
    cam = bpy.context.scene.camera
    if cam is None:
        data = bpy.data.cameras.new("Camera")
        cam = bpy.data.objects.new("Camera", data)
        bpy.context.scene.collection.objects.link(cam)
        bpy.context.scene.camera = cam
    cam.location = location
    cam.data.lens = lens
    direction = [t - l for t, l in zip(target, location)]
    import mathutils
    cam.rotation_euler = mathutils.Vector(direction).to_track_quat('-Z', 'Y').to_euler()
    return cam


def add_light(kind, location, energy=1000.0, rotation=(0.0, 0.0, 0.0), color=(1.0, 1.0, 1.0)):
    data = bpy.data.lights.new(name=kind.capitalize(), type=kind)
    data.energy = energy
    data.color = color
    ob = bpy.data.objects.new(kind.capitalize(), data)
    ob.location = location
    ob.rotation_euler = [math.radians(a) for a in rotation]
    bpy.context.scene.collection.objects.link(ob)
    return ob
