#pragma once
/// @file A procedural BODY_25 body for the synthetic world: anthropometric bone lengths,
/// a walking gait and a right-hand reach, posed by forward kinematics so every bone keeps
/// its length exactly.

#include <Eigen/Core>

namespace tcap {

/// Segment proportions as fractions of stature H (Drillis & Contini 1966, as tabulated in
/// Winter, "Biomechanics and Motor Control of Human Movement", Fig. 4.1). Heights are
/// above the floor for an upright stance; lengths are joint-to-joint. The head and foot
/// keypoint offsets are not in that table: they are set from typical adult head and foot
/// dimensions so the OpenPose keypoints sit plausibly.
struct BodyProportions {
  static constexpr double kShoulderHeight = 0.818;  ///< acromion height
  static constexpr double kNeckHeight = 0.830;      ///< OpenPose neck: just above the shoulder line
  static constexpr double kHipHeight = 0.530;       ///< hip joint (and MidHip) height
  static constexpr double kAnkleHeight = 0.039;     ///< malleolus height
  static constexpr double kShoulderWidth = 0.259;   ///< biacromial breadth
  static constexpr double kHipWidth = 0.191;        ///< hip breadth
  /// OpenPose/COCO hip keypoints lie between the joint centres and the trochanters:
  /// about 0.7 of the hip breadth apart.
  static constexpr double kHipKeypointSpacing = 0.7 * kHipWidth;
  static constexpr double kUpperArm = 0.186;  ///< shoulder to elbow
  static constexpr double kForearm = 0.146;   ///< elbow to wrist
  static constexpr double kThigh = kHipHeight - 0.285;     ///< hip to knee (knee height 0.285): 0.245
  static constexpr double kShank = 0.285 - kAnkleHeight;   ///< knee to ankle: 0.246
  static constexpr double kTrunk = kNeckHeight - kHipHeight;  ///< MidHip to neck, upright
  static constexpr double kShoulderDrop = kNeckHeight - kShoulderHeight;  ///< neck above shoulders
  static constexpr double kFootLength = 0.152;  ///< heel to toe tip
  /// Heel and toe keypoints sit this far above the floor when the foot is flat.
  static constexpr double kSoleClearance = 0.005;
};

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
