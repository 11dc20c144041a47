#pragma once
/// @file glTF 2.0 binary (.glb; Khronos, https://registry.khronos.org/glTF/) of one person's
/// animation with their body mesh, as Blender, Unity, Unreal and three.js import it.
/// Written with tinygltf (Debian's libtinygltf-dev), which lays out the JSON and BIN chunks.
///
/// Content:
///  - one node per exported joint (humanoid_joints.h names), Hips the root; at rest each
///    node is its rest offset with no rotation (SMPL-X's T-pose);
///  - one mesh node (the person, "person_<id>"), skinned (its skin: every joint node,
///    inverseBindMatrices the inverse rest transforms), with POSITION, NORMAL, JOINTS_0 and
///    WEIGHTS_0 (skinned_mesh.h) and, where the model has them, the expression morph targets
///    (named expression_<coefficient> in the mesh's extras.targetNames);
///  - one animation, LINEAR, key times frame / fps: the root's translation and every
///    joint's rotation relative to its parent (quaternions with the sign of the previous
///    key's, so interpolation takes the short way), and the morph target weights (the
///    frame's expression coefficients).
/// Axes: glTF is y up in metres; a tcap world point (x, y, z) is glTF's (x, z, -y), as for
/// BVH (BvhFromWorld), and Blender's importer (y up to z up) turns it back into tcap's.

#include <string>

#include "fusion/export/animated_skeleton.h"
#include "fusion/export/skinned_mesh.h"

namespace tcap::exporter {

/// The .glb bytes of `skeleton` with `mesh` (MakeSkinnedMesh of the skeleton's betas).
/// @throws std::invalid_argument for an invalid animation (CheckAnimatedSkeleton) or a mesh
/// whose influences name joints the skeleton lacks.
std::string GlbBytes(const AnimatedSkeleton& skeleton, const SkinnedMesh& mesh);

/// Writes GlbBytes to `path` (its folder must exist).
/// @throws IoError naming the file when it cannot be written; std::invalid_argument as GlbBytes.
void WriteGlb(const std::string& path, const AnimatedSkeleton& skeleton, const SkinnedMesh& mesh);

}  // namespace tcap::exporter
