"""Importing tcap's exports into Blender (run inside Blender: blender -b --python ...).

Each importer returns the armature it made; with the importers' default axes every file
lands in tcap's world frame (z up), in metres:
  BVH  (tcap export --format bvh): y up in centimetres; scale 0.01.
  GLB  (--format glb): y up in metres; glTF keys are in seconds, which Blender's importer
       turns into frames at the scene's frame rate, so the rate is set first (frame 0 is
       the file's first frame).
  FBX  (--format fbx): y up, UnitScaleFactor 100 (metres), its own frame rate (frame 1
       is the file's first frame).
"""
import builtins
import json
import struct

import bpy
import numpy
from io_anim_bvh import import_bvh as _bvh_importer

# Debian 12's Blender 3.4.1 runs on Python 3.11, which no longer has the 'U' file mode its
# BVH importer opens files with ("ValueError: invalid mode: 'rU'"); the importer gets an
# open() that drops it. Harmless where the importer has been fixed.
_bvh_importer.open = lambda file, mode="r", *args, **kwargs: builtins.open(file, mode.replace("U", ""), *args, **kwargs)
# Its glTF importer uses numpy.bool, which Debian 12's numpy 1.24 no longer has.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def _armature():
    return next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")


def import_bvh(path, scale=0.01):
    """Imports `path` as an armature (scene frame rate and length set from the file) and returns it."""
    bpy.ops.import_anim.bvh(filepath=path, global_scale=scale, frame_start=1, rotate_mode="NATIVE",
                            axis_forward="-Z", axis_up="Y", update_scene_fps=True, update_scene_duration=True)
    return _armature()


def glb_key_rate(path):
    """The frame rate of a tcap .glb's keys (evenly spaced, one per frame): from its first
    animation sampler's key count and time span (glTF keeps times, not a frame rate)."""
    with open(path, "rb") as f:
        magic, _, _ = struct.unpack("<4sII", f.read(12))
        length, kind = struct.unpack("<I4s", f.read(8))
        if magic != b"glTF" or kind != b"JSON":
            raise ValueError(path + ": not a binary glTF file")
        gltf = json.loads(f.read(length))
    keys = gltf["accessors"][gltf["animations"][0]["samplers"][0]["input"]]
    span = keys["max"][0] - keys["min"][0]
    return (keys["count"] - 1) / span if keys["count"] > 1 and span > 0 else 30.0


def import_gltf(path, fps=None):
    """Imports a .glb with its skinned mesh, its keys at `fps` frames per second (default:
    the file's own key rate); returns the armature."""
    fps = fps or glb_key_rate(path)
    bpy.context.scene.render.fps = round(fps)
    bpy.context.scene.render.fps_base = round(fps) / fps
    bpy.ops.import_scene.gltf(filepath=path)
    # Blender 3.4's importer sets each shape key's range from the first key's weight only
    # (min(coords[1:2]) in gltf2_blender_animation_weight.py), so expression weights below
    # or above it are clamped; the range becomes Blender's widest.
    for mesh in bpy.data.meshes:
        for key in (mesh.shape_keys.key_blocks if mesh.shape_keys else []):
            key.slider_min, key.slider_max = -10.0, 10.0
    return _armature()


def import_fbx(path):
    """Imports a binary .fbx with its skinned mesh (scene frame rate from the file); returns the armature."""
    bpy.ops.import_scene.fbx(filepath=path)
    return _armature()


def import_any(path, scale=0.01, fps=None):
    """The importer of `path`'s extension (.bvh, .glb, .fbx)."""
    if path.endswith(".glb"):
        return import_gltf(path, fps)
    if path.endswith(".fbx"):
        return import_fbx(path)
    return import_bvh(path, scale)
