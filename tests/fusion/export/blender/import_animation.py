"""Imports a tcap export (BVH, GLB or FBX) into Blender the way a user would, and reports
what Blender made of it.

Run by tests/fusion/export/blender_import_test.cc:
    blender -b --factory-startup --python import_animation.py -- FILE SCALE FPS FRAME OUT.json
SCALE is the BVH importer's scale (0.01 for a file in centimetres), FPS the frame rate a
GLB's keys are read at, FRAME the file's frame (0 = first) whose bone positions are
reported. Writes OUT.json: the armature's bone names, the imported action's frame range,
the scene's frame rate, the vertex count of the meshes the armature deforms and, at
FRAME, the world position (Blender's axes, metres) of the head of every bone and the value
of every shape key (morph target) of those meshes.
"""
import json
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "tools", "blender"))
from tcap_import import import_any  # noqa: E402

path, scale, fps, frame, out = sys.argv[sys.argv.index("--") + 1:]
armature = import_any(path, float(scale), float(fps) or None)  # 0: the GLB's own key rate
scene = bpy.context.scene
first, last = armature.animation_data.action.frame_range
scene.frame_set(int(round(first)) + int(frame))
heads = {b.name: list(armature.matrix_world @ b.head) for b in armature.pose.bones}
meshes = [o for o in scene.objects if o.type == "MESH" and o.parent == armature]
shape_keys = {k.name: k.value for m in meshes if m.data.shape_keys for k in m.data.shape_keys.key_blocks[1:]}
with open(out, "w") as f:
    json.dump({"bones": [b.name for b in armature.data.bones], "frame_range": [first, last],
               "fps": scene.render.fps / scene.render.fps_base, "heads": heads,
               "mesh_vertices": sum(len(m.data.vertices) for m in meshes), "shape_keys": shape_keys}, f)
