#pragma once
/// @file BVH (Biovision hierarchy) of one person's animation, as animation tools and game
/// engines import it (Blender, MotionBuilder, Unity, Unreal):
///
///   HIERARCHY
///   ROOT Hips { OFFSET 0 0 0  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
///     JOINT Spine { OFFSET x y z  CHANNELS 3 Zrotation Xrotation Yrotation ... } ... }
///   MOTION
///   Frames: N
///   Frame Time: 1 / fps
///   one line per frame: the channels in hierarchy order
///
/// Axes: BVH is y up. tcap's world is z up; BVH's (X, Y, Z) is tcap's (x, z, -y), the
/// inverse of the axis change Blender's BVH importer makes by default (forward -Z, up Y),
/// so Blender shows the animation in tcap's world frame. The rest pose is SMPL-X's T-pose
/// (model frame: y up, facing +Z, the person's left along +X), so each joint's rotation is
/// the fit's own relative rotation and the root's is the global orientation turned into
/// BVH's axes.
/// Rotations: degrees, R = Rz Rx Ry (a joint's vector v in its parent's frame is R v);
/// successive frames take the nearest equivalent angles (no 360 degree jumps).
/// Lengths: OFFSETs are the rest skeleton's bones; the root's OFFSET is zero and its
/// position channels give the pelvis in BVH's world, which every importer reads the same
/// whether it adds the root OFFSET or not. End Site: a leaf's tip (animated_skeleton.h).

#include <Eigen/Core>
#include <string>

#include "fusion/export/animated_skeleton.h"

namespace tcap::exporter {

/// Options of WriteBvh.
struct BvhOptions {
  /// Length unit of OFFSETs and positions, per metre. Default 100: centimetres, the unit
  /// of most BVH files (import into Blender with scale 0.01 to get metres).
  double units_per_metre = 100.0;

  /// @throws std::invalid_argument naming the field unless units_per_metre > 0.
  void Validate() const;
};

/// BVH's world axes from tcap's: (x, y, z) -> (x, z, -y).
Eigen::Matrix3d BvhFromWorld();

/// The BVH text of `skeleton`.
/// @throws std::invalid_argument for invalid options or animation (CheckAnimatedSkeleton).
std::string BvhText(const AnimatedSkeleton& skeleton, const BvhOptions& options = {});

/// Writes BvhText to `path` (its folder must exist).
/// @throws IoError naming the file when it cannot be written; std::invalid_argument as BvhText.
void WriteBvh(const std::string& path, const AnimatedSkeleton& skeleton, const BvhOptions& options = {});

}  // namespace tcap::exporter
