"""Renders one frame of a tcap export (BVH, GLB or FBX): a picture to check it by eye.

    blender -b --factory-startup --python tools/blender/render_export.py -- FILE OUT.png
            [--frame N] [--view front|side] [--size PX] [--scale 0.01] [--fps HZ]

Imports FILE (.bvh, .glb or .fbx; tcap_import.py: tcap's world, metres, z up), poses it at
the file's frame N (0 = first; default the middle). A BVH is drawn as a stick figure, every
bone a tapered rod with a ball at its head: the person's left side blue, right side red,
spine and head grey. A GLB or FBX shows its skinned mesh, as the armature deforms it, in a
skin tone. On a floor grid at z = 0; the camera looks at the person from the front (the
direction the hips face) or from their right side, from 4.5 m. Cycles on the CPU (no GPU
or display needed). --scale is the BVH importer's, --fps the rate of a GLB's keys.
"""
import argparse
import math
import os
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tcap_import import import_any  # noqa: E402


def material(name, rgb):
    m = bpy.data.materials.new(name)
    m.diffuse_color = (*rgb, 1.0)
    m.use_nodes = True
    m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (*rgb, 1.0)
    return m


def rod(bm, head, tail, radius, material_index):
    """A cone from head to tail and a ball at the head, into `bm`."""
    axis = tail - head
    if axis.length < 1e-6:
        return
    rotation = axis.normalized().to_track_quat("Z", "Y").to_matrix().to_4x4()
    placed = Matrix.Translation((head + tail) / 2) @ rotation
    faces = bmesh.ops.create_cone(bm, cap_ends=True, segments=12, radius1=radius, radius2=radius * 0.5,
                                  depth=axis.length, matrix=placed)["verts"]
    ball = bmesh.ops.create_uvsphere(bm, u_segments=12, v_segments=8, radius=radius * 1.3,
                                     matrix=Matrix.Translation(head))["verts"]
    for f in {f for v in faces + ball for f in v.link_faces}:
        f.material_index = material_index


def stick_figure(armature):
    """One mesh of every bone at the current frame (world positions), with left/right/centre materials."""
    mesh = bpy.data.meshes.new("bones")
    for name, rgb in (("centre", (0.6, 0.6, 0.6)), ("left", (0.1, 0.3, 0.9)), ("right", (0.9, 0.15, 0.1))):
        mesh.materials.append(material(name, rgb))
    bm = bmesh.new()
    for bone in armature.pose.bones:
        head, tail = armature.matrix_world @ bone.head, armature.matrix_world @ bone.tail
        finger = any(f in bone.name for f in ("Thumb", "Index", "Middle", "Ring", "Pinky"))
        side = 1 if bone.name.startswith("Left") else 2 if bone.name.startswith("Right") else 0
        rod(bm, head, tail, 0.005 if finger else 0.022, side)
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new("bones", mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def skin(armature):
    """Gives the meshes `armature` deforms a skin-tone material; returns them."""
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH" and o.parent == armature]
    tone = material("skin", (0.8, 0.6, 0.48))
    for mesh in meshes:
        mesh.data.materials.clear()
        mesh.data.materials.append(tone)
    return meshes


def floor(centre):
    """A 4 m grey floor at z = 0 with a darker 0.5 m grid, under `centre`."""
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=8, y_subdivisions=8, size=4.0,
                                    location=(centre.x, centre.y, 0.0))
    grid = bpy.context.active_object
    grid.data.materials.append(material("floor", (0.85, 0.85, 0.8)))
    wire = grid.modifiers.new("grid lines", "WIREFRAME")
    wire.thickness = 0.01
    wire.use_replace = False
    wire.material_offset = 1
    grid.data.materials.append(material("grid", (0.3, 0.3, 0.3)))


def look_from(position, target, lens=50.0):
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    cam.data.lens = lens
    cam.location = position
    cam.rotation_euler = (target - position).to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.collection.objects.link(cam)
    bpy.context.scene.camera = cam


def main():
    args = argparse.ArgumentParser(prog="render_export.py")
    args.add_argument("file")
    args.add_argument("png")
    args.add_argument("--frame", type=int, default=-1, help="file frame, 0 = first (default: the middle)")
    args.add_argument("--view", choices=("front", "side"), default="front")
    args.add_argument("--size", type=int, default=800)
    args.add_argument("--scale", type=float, default=0.01, help="BVH importer scale (0.01: the file is in cm)")
    args.add_argument("--fps", type=float, default=None, help="frame rate of a GLB's keys (default: the file's own)")
    a = args.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])

    for obj in list(bpy.data.objects):  # the factory scene's cube, camera and light
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    armature = import_any(a.file, a.scale, a.fps)
    first, last = (int(round(f)) for f in armature.animation_data.action.frame_range)
    frame = first + (a.frame if a.frame >= 0 else (last - first) // 2)
    scene.frame_set(frame)
    armature.hide_render = True

    bones = armature.pose.bones
    world = armature.matrix_world
    hips = world @ bones["Hips"].head
    left = (world @ bones["LeftUpLeg"].head) - (world @ bones["RightUpLeg"].head)
    left.z = 0.0
    left.normalize()
    up = Vector((0.0, 0.0, 1.0))
    forward = left.cross(up)  # the model's x (left) cross y (up) is z (forward)
    target = Vector((hips.x, hips.y, 0.9))
    look_from(target + 4.5 * (forward if a.view == "front" else -left), target)
    if not skin(armature):
        stick_figure(armature)
    floor(hips)
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(40), 0.0, math.atan2(forward.y, forward.x) + math.radians(70))
    scene.collection.objects.link(sun)

    scene.render.engine = "CYCLES"
    scene.cycles.samples = 32
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = a.size
    scene.render.filepath = os.path.abspath(a.png)
    bpy.ops.render.render(write_still=True)
    heights = {n: round((world @ bones[n].head).z, 3) for n in ("Head", "Hips", "LeftHand", "RightHand", "LeftFoot")}
    print(f"render_export: frame {frame - first} of {last - first + 1}, {a.view} view, joint heights (m) {heights}; "
          f"wrote {scene.render.filepath}")


main()
