#pragma once
/// @file One fitted person as the VMC protocol (Virtual Motion Capture, protocol.vmc.info)
/// carries it to engines: Unity's HumanBodyBones names, each bone's local position and
/// rotation in Unity's frame (left-handed, y up, metres), and face blend values.
///
/// Frames: the SMPL-X model frame (x to the person's left, y up, z forward) becomes the
/// avatar's (x to its right, y up, z forward) by mirroring x; tcap's world (z up) becomes
/// Unity's by swapping y and z. A rotation R of one becomes M R M of the other (M the
/// mirror), which is again a rotation. Every SMPL-X joint frame is aligned at rest (the
/// T-pose), so a bone's local rotation is its pose parameter, as a normalised humanoid
/// avatar (identity local rotations in its T-pose) expects.

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "common/body_model/body_model.h"
#include "fusion/output/smpl_writer.h"

namespace tcap::exporter {

/// One bone of a VMC frame.
struct VmcBone {
  std::string name;  ///< Unity HumanBodyBones name, e.g. "LeftUpperArm"
  /// Unity local position (m): from the parent bone at rest; for Hips, the pelvis in the
  /// capture's world (the root being identity).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< Unity local rotation (unit)
};

/// One person's VMC frame.
struct VmcFrame {
  std::vector<VmcBone> bones;  ///< the 52 humanoid joints (humanoid_joints.h), parents first
  /// Blend values: "A" (mouth open, 0-1) from the jaw, then "tcap_expression_<k>" the raw
  /// SMPL-X expression coefficients (for a receiver that maps them to its avatar's shapes).
  std::vector<std::pair<std::string, double>> blends;
};

/// Unity's HumanBodyBones name of every humanoid joint, in HumanoidJoints() order (Hips,
/// LeftUpperLeg, ..., LeftThumbProximal/Intermediate/Distal, LeftLittleProximal, ...).
const std::vector<std::string>& UnityBoneNames();

/// Jaw opening (radians about the model's x axis) that counts as a fully open mouth ("A" = 1).
inline constexpr double kJawFullyOpenRad = 0.5;

/// The VMC frame of `person` (its params and posed joints, as the fit gives them); `model`
/// gives the rest bone offsets of the person's shape.
VmcFrame MakeVmcFrame(const BodyModel& model, const FittedPerson& person);

}  // namespace tcap::exporter
