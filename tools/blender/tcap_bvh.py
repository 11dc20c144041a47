"""Importing a tcap BVH into Blender (run inside Blender: blender -b --python ...).

tcap writes BVH y up in centimetres (tcap export --format bvh); Blender's importer with its
default axes (forward -Z, up Y) and scale 0.01 puts it in tcap's world frame in metres.
"""
import builtins

import bpy
from io_anim_bvh import import_bvh as _importer

# Debian 12's Blender 3.4.1 runs on Python 3.11, which no longer has the 'U' file mode its
# BVH importer opens files with ("ValueError: invalid mode: 'rU'"); the importer gets an
# open() that drops it. Harmless where the importer has been fixed.
_importer.open = lambda file, mode="r", *args, **kwargs: builtins.open(file, mode.replace("U", ""), *args, **kwargs)


def import_bvh(path, scale=0.01):
    """Imports `path` as an armature (scene frame rate and length set from the file) and returns it."""
    bpy.ops.import_anim.bvh(filepath=path, global_scale=scale, frame_start=1, rotate_mode="NATIVE",
                            axis_forward="-Z", axis_up="Y", update_scene_fps=True, update_scene_duration=True)
    return next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
