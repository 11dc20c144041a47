#pragma once
/// @file Camera poses chained through a pose graph: every capture of an object (a board) seen
/// by two cameras gives their relative pose; the estimates of each pair are averaged over the
/// captures that agree, and the cameras are chained to a reference along a maximum spanning
/// tree, the pair with the most agreeing captures first.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace tcap {

/// A rigid transform named by direction, b_from_a: X_b = R X_a + t.
struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  RigidTransform Inverse() const;
  /// (this * other): applies `other` first.
  RigidTransform operator*(const RigidTransform& other) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const { return R * x + t; }
};

/// Options of ChainCameraPoses.
struct PoseGraphOptions {
  /// Two captures' estimates of one camera pair agree within this rotation (degrees) ...
  double max_rotation_deg = 2.0;
  /// ... and this translation (metres) plus `max_translation_fraction` of the baseline.
  double max_translation_m = 0.02;
  double max_translation_fraction = 0.02;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// The chained poses.
struct PoseGraph {
  std::vector<std::optional<RigidTransform>> cam_from_reference;  ///< nullopt: not connected
  std::vector<int> parent;   ///< the camera each was chained from (-1: the reference, unconnected)
  std::vector<int> support;  ///< agreeing captures on that edge (0 for the reference)
};

/// Chains the cameras from `object_in_cam[k][c]` (cam_c_from_object in capture k; nullopt
/// where camera c did not see it) to camera `reference`.
/// @throws std::invalid_argument for invalid options, ragged captures or a bad reference.
PoseGraph ChainCameraPoses(const std::vector<std::vector<std::optional<RigidTransform>>>& object_in_cam,
                           int reference, const PoseGraphOptions& options = {});

}  // namespace tcap
