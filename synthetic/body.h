#pragma once
/// @file A procedural BODY_25 body for the synthetic world: anthropometric bone lengths,
/// a walking gait and a right-hand reach, posed by forward kinematics so every bone keeps
/// its length exactly.

#include <Eigen/Core>

#include "common/body_model/anthropometry.h"

namespace tcap {

/// The motion state that determines one pose. The body frame has x forward, y to the
/// person's left and z up; `heading` rotates it about the world z axis.
struct BodyState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< floor point under MidHip (m)
  double heading = 0.0;         ///< facing direction, radians counter-clockwise from world +x
  double gait_phase = 0.0;      ///< right-leg gait phase (rad); the left leg lags by pi
  double gait_amplitude = 0.0;  ///< 0 when standing, 1 for a brisk 1.3 m/s walk
  double head_yaw = 0.0;        ///< head rotation relative to the shoulders (rad)
};

/// A world point the right wrist moves to, blended with the gait arm swing by `weight`
/// (0 = free swing, 1 = wrist exactly at `point` when reachable).
struct ReachTarget {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double weight = 0.0;
};

/// Poses a BODY_25 body (Body25Layout() joint order) of the given stature (m). Returns
/// 3 x 25 world coordinates (m), z up, with the lowest heel/toe keypoint at
/// BodyProportions::kSoleClearance * stature above the floor z = 0. `reach` (optional)
/// drives the right arm by two-bone inverse kinematics.
Eigen::Matrix3Xd PoseBody25(double stature, const BodyState& state, const ReachTarget* reach = nullptr);

}  // namespace tcap
