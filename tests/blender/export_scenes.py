"""Exports the Blender test scenes with Blender's own POV-Ray exporter add-on (render_povray).

  blender -b --factory-startup -noaudio --python tests/blender/export_scenes.py -- \
      --out DIR [--radiosity] [--width 160 --height 120] [scene ...]

For each scenes/<name>.py (all of them, or the ones named): start from Blender's factory
startup file, enable the add-on, set the render engine to POV-Ray, let the module's
build(kit) make the scene as a user would, then call the add-on's own write_pov() and
write_pov_ini(), giving DIR/<name>.pov and DIR/<name>.ini (the .ini names DIR/<name>.png as
its output). --radiosity keeps the exporter's radiosity (on by default in the add-on);
without it the scene is exported with the add-on's radiosity switch (scene.pov.radio_enable)
off. Exits 1 if any scene failed to build or export (the others are still written).
"""
import argparse
import importlib.util
import os
import sys
import traceback

import addon_utils
import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="export_scenes.py")
    p.add_argument("--out", required=True)
    p.add_argument("--radiosity", action="store_true")
    p.add_argument("--width", type=int, default=160)
    p.add_argument("--height", type=int, default=120)
    p.add_argument("scenes", nargs="*")
    return p.parse_args(argv)


def scene_names():
    folder = os.path.join(HERE, "scenes")
    return sorted(f[:-3] for f in os.listdir(folder) if f.endswith(".py") and not f.startswith("_"))


def load_scene_module(name):
    path = os.path.join(HERE, "scenes", name + ".py")
    spec = importlib.util.spec_from_file_location("blender_scene_" + name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def export_one(name, args):
    bpy.ops.wm.read_factory_settings(use_empty=False)
    addon_utils.enable("render_povray", default_set=True)
    import scene_kit
    from render_povray import render as pov_render

    scene = bpy.context.scene
    scene.render.engine = 'POVRAY_RENDER'
    scene.render.resolution_x = args.width
    scene.render.resolution_y = args.height
    scene.render.resolution_percentage = 100
    module = load_scene_module(name)
    kit = scene_kit
    kit.out_dir = args.out
    module.build(kit)
    scene = bpy.context.scene
    scene.pov.radio_enable = bool(args.radiosity)
    # what the interface does after each edit: recompute the objects' world matrices
    # (the exporter reads matrix_world)
    bpy.context.view_layer.update()
    base = os.path.join(args.out, name)
    pov_render.write_pov(base + ".pov", scene)
    pov_render.write_pov_ini(base + ".ini", base + ".log", base + ".pov", base + ".png")


def main():
    args = parse_args()
    os.makedirs(args.out, exist_ok=True)
    names = args.scenes or scene_names()
    failed = []
    for name in names:
        for ext in (".pov", ".ini"):
            if os.path.exists(os.path.join(args.out, name + ext)):
                os.remove(os.path.join(args.out, name + ext))
        try:
            export_one(name, args)
            print("exported %s" % name)
        except Exception:
            traceback.print_exc()
            print("FAILED to export %s" % name)
            failed.append(name)
    if failed:
        print("export failed for: " + " ".join(failed))
        sys.stdout.flush()
        os._exit(1)


main()
