"""Imports a BVH file into Blender the way a user would, and reports what Blender made of it.

Run by tests/fusion/export/blender_import_test.cc:
    blender -b --factory-startup --python import_bvh.py -- FILE.bvh SCALE FRAME OUT.json
SCALE is the importer's scale (0.01 for a file in centimetres), FRAME the file's frame
(0 = first) whose bone positions are reported. Writes OUT.json: the armature's bone names,
the imported action's frame range, the scene's frame rate and, at FRAME, the world
position (Blender's axes, metres) of the head of every bone.
"""
import builtins
import json
import sys

import bpy
from io_anim_bvh import import_bvh

# Debian 12's Blender 3.4.1 runs on Python 3.11, which no longer has the 'U' file mode its
# BVH importer opens files with ("ValueError: invalid mode: 'rU'"); the importer gets an
# open() that drops it.
import_bvh.open = lambda file, mode="r", *args, **kwargs: builtins.open(file, mode.replace("U", ""), *args, **kwargs)

bvh, scale, frame, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.import_anim.bvh(filepath=bvh, global_scale=float(scale), frame_start=1, rotate_mode="NATIVE",
                        axis_forward="-Z", axis_up="Y", update_scene_fps=True, update_scene_duration=True)
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
scene = bpy.context.scene
first, last = armature.animation_data.action.frame_range
scene.frame_set(int(first) + int(frame))
heads = {b.name: list(armature.matrix_world @ b.head) for b in armature.pose.bones}
with open(out, "w") as f:
    json.dump({"bones": [b.name for b in armature.data.bones], "frame_range": [first, last],
               "fps": scene.render.fps / scene.render.fps_base, "heads": heads}, f)
