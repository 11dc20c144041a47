#pragma once
/// @file The SMPL-X joint tree and parameter layout (Pavlakos et al., "Expressive Body
/// Capture: 3D Hands, Face, and Body from a Single Image", CVPR 2019): 55 joints, each
/// posed by an axis-angle rotation relative to its parent, plus translation, 10 shape and
/// 10 expression coefficients. Both the official model files and tcap's built-in model
/// use this layout, so parameters are interchangeable between them.
///
/// Model frame (SMPL-X's canonical frame): x to the person's left, y up, z forward; the
/// rest pose is a T-pose with every joint frame aligned with the model frame.

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace tcap::smplx {

inline constexpr int kJointCount = 55;
inline constexpr int kBodyPoseJointCount = 21;  ///< joints 1..21: SMPL-X's body_pose
inline constexpr int kHandJointCount = 15;      ///< per hand
inline constexpr int kShapeCount = 10;
inline constexpr int kExpressionCount = 10;

/// SMPL-X joint indices. Hand joints run index, middle, pinky, ring, thumb (3 each, proximal first).
enum Joint : int {
  kPelvis = 0, kLeftHip, kRightHip, kSpine1, kLeftKnee, kRightKnee, kSpine2, kLeftAnkle, kRightAnkle, kSpine3,
  kLeftFoot, kRightFoot, kNeck, kLeftCollar, kRightCollar, kHead, kLeftShoulder, kRightShoulder, kLeftElbow,
  kRightElbow, kLeftWrist, kRightWrist, kJaw, kLeftEye, kRightEye,
  kLeftIndex1, kLeftIndex2, kLeftIndex3, kLeftMiddle1, kLeftMiddle2, kLeftMiddle3, kLeftPinky1, kLeftPinky2,
  kLeftPinky3, kLeftRing1, kLeftRing2, kLeftRing3, kLeftThumb1, kLeftThumb2, kLeftThumb3,
  kRightIndex1, kRightIndex2, kRightIndex3, kRightMiddle1, kRightMiddle2, kRightMiddle3, kRightPinky1,
  kRightPinky2, kRightPinky3, kRightRing1, kRightRing2, kRightRing3, kRightThumb1, kRightThumb2, kRightThumb3,
};
inline constexpr int kLeftHandFirstJoint = kLeftIndex1;
inline constexpr int kRightHandFirstJoint = kRightIndex1;

/// Parent of every joint (-1 for the pelvis); parents always precede their children.
const std::array<int, kJointCount>& Parents();
/// SMPL-X's joint names ("pelvis", "left_hip", ..., "right_thumb3").
std::string_view JointName(int joint);
/// Index of the joint called `name`, or -1.
int JointIndex(std::string_view name);
/// Whether `ancestor` is `joint` or lies on its path to the root.
bool IsAncestorOrSelf(int ancestor, int joint);

/// Layout of the flat parameter vector used by fitting: translation, then the 55 joint
/// rotations (joint j at kPoseOffset + 3 j; joint 0 is the global orientation), then
/// shape, then expression.
inline constexpr int kTranslOffset = 0;
inline constexpr int kPoseOffset = 3;
inline constexpr int kBetasOffset = kPoseOffset + 3 * kJointCount;      // 168
inline constexpr int kExpressionOffset = kBetasOffset + kShapeCount;    // 178
inline constexpr int kParamCount = kExpressionOffset + kExpressionCount;  // 188

}  // namespace tcap::smplx

namespace tcap {

/// The parameters of one SMPL-X-layout body. Hand poses are absolute (a flat hand is zero,
/// as SMPL-X with flat_hand_mean = true); the model's hand means are only priors.
struct BodyModelParams {
  /// Column j: axis-angle (rad) of joint j relative to its parent; column 0 is the global
  /// orientation, applied about the pelvis joint.
  Eigen::Matrix<double, 3, smplx::kJointCount> pose = Eigen::Matrix<double, 3, smplx::kJointCount>::Zero();
  Eigen::Vector3d transl = Eigen::Vector3d::Zero();  ///< m, added to every posed point
  Eigen::Matrix<double, smplx::kShapeCount, 1> betas = Eigen::Matrix<double, smplx::kShapeCount, 1>::Zero();
  Eigen::Matrix<double, smplx::kExpressionCount, 1> expression =
      Eigen::Matrix<double, smplx::kExpressionCount, 1>::Zero();

  /// SMPL-X's named arrays, as flat vectors: global_orient (3), body_pose (63),
  /// jaw_pose, leye_pose, reye_pose (3 each), left_hand_pose, right_hand_pose (45 each).
  Eigen::VectorXd Joints(int first_joint, int count) const;
  void SetJoints(int first_joint, const Eigen::VectorXd& axis_angles);
  Eigen::VectorXd body_pose() const { return Joints(1, smplx::kBodyPoseJointCount); }
  Eigen::VectorXd left_hand_pose() const { return Joints(smplx::kLeftHandFirstJoint, smplx::kHandJointCount); }
  Eigen::VectorXd right_hand_pose() const { return Joints(smplx::kRightHandFirstJoint, smplx::kHandJointCount); }

  /// The flat fitting vector (see smplx::kParamCount) and back.
  Eigen::Matrix<double, smplx::kParamCount, 1> ToVector() const;
  static BodyModelParams FromVector(const double* values);
};

}  // namespace tcap
