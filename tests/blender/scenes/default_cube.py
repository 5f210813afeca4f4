"""Blender's startup scene exactly as it opens: the default cube, its light and camera."""


def build(kit):
    pass
