#pragma once
/// @file FBX (Autodesk's binary FBX 7.4, as Assimp writes it) of one person's animation
/// with their body mesh: the format of Unity's and Unreal's humanoid retargeting, Maya and
/// MotionBuilder, which Blender's importer also reads (binary FBX 7.x only).
///
/// Written by Assimp (Debian's libassimp-dev), a maintained library that reads and writes
/// both formats, rather than by a hand-written FBX writer (FBX has no public
/// specification). The route: tcap's own glTF (gltf_writer.h) is read by Assimp's glTF 2.0
/// importer and written by its FBX exporter, so the FBX holds the same nodes, skinned mesh
/// and animation as the .glb, converted by one library, and there is one scene builder in
/// tcap to keep right (building Assimp's aiScene by hand would be a second copy of it).
/// Axes and units are glTF's (y up, metres); the file says so (UpAxis, UnitScaleFactor
/// 100: metres). Debian 12's Assimp (5.2.5) needs two corrections on the way: key times
/// given in seconds (its FBX exporter ignores the ticks per second of the glTF importer's
/// millisecond keys) and fbx_fixup.h on the written bytes (missing null records that make
/// Blender refuse the file; centimetres and 24 fps in GlobalSettings).
/// No morph targets: Assimp 5.2 writes blend shapes whose Geometry names lack their class
/// (Blender's importer stops on them) and not their animation, so the mesh goes without.

#include <string>

#include "fusion/export/animated_skeleton.h"
#include "fusion/export/skinned_mesh.h"

namespace tcap::exporter {

/// Writes the FBX of `skeleton` with `mesh` (less its morph targets) to `path` (its folder must exist).
/// @throws IoError naming the file when Assimp cannot read the scene back or write it (with
/// Assimp's message); std::invalid_argument as GlbBytes.
void WriteFbx(const std::string& path, const AnimatedSkeleton& skeleton, const SkinnedMesh& mesh);

}  // namespace tcap::exporter
