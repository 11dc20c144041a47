#pragma once
/// @file What every animation export (BVH, glTF, FBX) writes: one person's skeleton with
/// its rest pose and shape and, per run frame, the world transform of every joint and the
/// face expression.
/// The writers only convert axes, units and rotation formats; which pose each frame gets
/// (fit, skeleton, held) is decided once, when the animation is made (person_animation.h).
///
/// Frames: rest offsets are in the model frame of SMPL-X (metres; x to the person's left,
/// y up, z forward), in which every joint frame is aligned at rest (the T-pose). A frame's
/// world_from_joint maps a joint's frame into tcap's world (metres, z up), so a child's
/// position is world_from_joint[parent] * rest_offset, exactly.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/body_model/smplx_layout.h"

namespace tcap::exporter {

/// One joint of the exported skeleton.
struct SkeletonJoint {
  std::string name;                 ///< humanoid name (humanoid_joints.h)
  int parent = -1;                  ///< index of the parent joint; -1 for the root; parents first
  /// From the parent at rest (model frame, m); the root's: its rest position.
  Eigen::Vector3d rest_offset = Eigen::Vector3d::Zero();
  /// A leaf's tip from the joint at rest (model frame, m), e.g. the fingertip of a third
  /// finger joint (BVH's End Site); zero for joints with children.
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero();
};

/// Where a frame's pose came from.
enum class PoseSource {
  kFit,       ///< the run's fitted SMPL-X body of that frame
  kSkeleton,  ///< a body fitted here to the frame's 3D skeleton (the run had no fit for it)
  kHeld,      ///< the person was absent (or not posable): the nearest earlier pose, held
};

/// One frame of the animation.
struct SkeletonPose {
  std::vector<Eigen::Isometry3d> world_from_joint;  ///< one per joint (tcap world, m)
  /// The body model's expression coefficients of the frame (the fit's; zero for a frame
  /// fitted to its skeleton), for formats with morph targets (gltf_writer.h).
  Eigen::Matrix<double, smplx::kExpressionCount, 1> expression =
      Eigen::Matrix<double, smplx::kExpressionCount, 1>::Zero();
  PoseSource source = PoseSource::kFit;
};

/// One person's animation over consecutive run frames.
struct AnimatedSkeleton {
  int person_id = 0;
  double fps = 0.0;       ///< frames per second (> 0)
  int first_frame = 0;    ///< run frame of frames[0]
  /// The shape of the rest skeleton (and of an exported mesh): the person's mean betas.
  Eigen::Matrix<double, smplx::kShapeCount, 1> betas = Eigen::Matrix<double, smplx::kShapeCount, 1>::Zero();
  std::vector<SkeletonJoint> joints;
  std::vector<SkeletonPose> frames;

  int joint_count() const { return static_cast<int>(joints.size()); }
  int frame_count() const { return static_cast<int>(frames.size()); }
  /// Frames whose pose came from `source`.
  int CountFrames(PoseSource source) const;
  /// World position (m) of joint `j` in frames[f].
  Eigen::Vector3d Position(int f, int j) const { return frames[f].world_from_joint[j].translation(); }
};

/// What the writers need of an animation: fps > 0, at least one joint and one frame, joint
/// 0 the only root, parents before children, a transform per joint in every frame.
/// @throws std::invalid_argument naming the person and the first problem.
void CheckAnimatedSkeleton(const AnimatedSkeleton& skeleton);

}  // namespace tcap::exporter
