#include "synthetic/body.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "common/skeleton/body25.h"

namespace tcap {
namespace {

using namespace body25;  // the joint indices

using P = BodyProportions;
constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d Yaw(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// A direction in the sagittal plane tilted forward by `pitch` from straight down, then
// pushed sideways by `lateral` (body y) and renormalised: limbs hang slightly outwards
// so the hands clear the hips.
Eigen::Vector3d LimbDirection(double pitch, double lateral) {
  return Eigen::Vector3d(std::sin(pitch), lateral, -std::cos(pitch)).normalized();
}

// Unit vectors are blended and renormalised (nlerp): a bone stays a unit direction times
// its length, so blending never changes a bone length.
Eigen::Vector3d Blend(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w) {
  const Eigen::Vector3d mixed = (1.0 - w) * a + w * b;
  return mixed.norm() > 1e-9 ? mixed.normalized() : b;
}

// Two-bone IK: unit directions of the upper and lower bone (lengths la, lb) from the root
// `root` towards `target`, bending towards `pole`. Unreachable targets are approached as
// far as the chain allows.
void SolveTwoBone(const Eigen::Vector3d& root, const Eigen::Vector3d& target, double la, double lb,
                  const Eigen::Vector3d& pole, Eigen::Vector3d* upper, Eigen::Vector3d* lower) {
  Eigen::Vector3d d = target - root;
  const double raw = d.norm();
  d = raw > 1e-9 ? Eigen::Vector3d(d / raw) : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
  const double c = std::clamp(raw, std::abs(la - lb) + 1e-4, la + lb - 1e-6);
  Eigen::Vector3d bend = pole - pole.dot(d) * d;
  if (bend.norm() < 1e-6) bend = d.unitOrthogonal();
  bend.normalize();
  const double cos_a = std::clamp((la * la + c * c - lb * lb) / (2.0 * la * c), -1.0, 1.0);
  const double sin_a = std::sqrt(1.0 - cos_a * cos_a);
  *upper = cos_a * d + sin_a * bend;
  const Eigen::Vector3d elbow = root + la * *upper;
  *lower = (root + c * d - elbow).normalized();
}

struct Leg {
  Eigen::Vector3d hip, knee, ankle, big_toe, small_toe, heel;
};

// One leg relative to MidHip (body frame, before the pelvis is lifted). `medial` is +1
// for the right leg (its midline side is +y) and -1 for the left.
Leg PoseLeg(double H, const Eigen::Vector3d& hip, double phase, double amplitude, double medial) {
  // Sagittal-plane gait curves: hip flexion swings sinusoidally around a slight forward
  // bias; the knee flexes strongly in mid-swing (hip moving forward, just before its
  // maximum) and a little in mid-stance, which flattens the pelvis bob to a few cm.
  const double hip_flex = amplitude * (0.06 + 0.38 * std::sin(phase));
  const double swing = std::max(0.0, std::cos(phase + 0.35));
  const double stance = std::max(0.0, -std::cos(phase));
  const double knee_flex = amplitude * (0.08 + 0.95 * swing * swing + 0.15 * stance * stance);
  const double shank_pitch = hip_flex - knee_flex;
  // Toes up at heel strike (phase pi/2), flat in mid-stance (pi), down at toe-off (3 pi/2).
  const double foot_pitch = amplitude * 0.3 * std::sin(phase);
  Leg leg;
  leg.hip = hip;
  leg.knee = hip + P::kThigh * H * LimbDirection(hip_flex, 0.0);
  leg.ankle = leg.knee + P::kShank * H * LimbDirection(shank_pitch, 0.0);
  const Eigen::Vector3d fx(std::cos(foot_pitch), 0.0, std::sin(foot_pitch));
  const Eigen::Vector3d fy = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d fz(-std::sin(foot_pitch), 0.0, std::cos(foot_pitch));
  auto foot = [&](double forward, double side, double up) {
    return Eigen::Vector3d(leg.ankle + H * (forward * fx + side * fy + up * fz));
  };
  const double sole = P::kSoleClearance - P::kAnkleHeight;  // keypoint height below the ankle
  leg.heel = foot(-0.25 * P::kFootLength, 0.0, sole);
  leg.big_toe = foot(0.75 * P::kFootLength, 0.012 * medial, sole);
  leg.small_toe = foot(0.62 * P::kFootLength, -0.028 * medial, sole);
  return leg;
}

/// Both legs, posed by PoseLeg from the yawing pelvis and lifted so that the lowest sole
/// keypoint rests on the floor, into J; returns the lift, which is MidHip.
Eigen::Vector3d PutLegs(double H, double phase, double amp, Eigen::Matrix3Xd* J) {
  // Pelvis: yaws with the swinging leg (right hip forward with the right leg).
  const Eigen::Matrix3d pelvis = Yaw(0.08 * amp * std::sin(phase));
  const double half_hips = 0.5 * P::kHipKeypointSpacing * H;
  const Leg right = PoseLeg(H, pelvis * Eigen::Vector3d(0, -half_hips, 0), phase, amp, +1.0);
  const Leg left = PoseLeg(H, pelvis * Eigen::Vector3d(0, half_hips, 0), phase + kPi, amp, -1.0);
  // Lift the pelvis so the lowest sole keypoint rests on the floor: the vertical bob of
  // walking follows from the leg geometry instead of being scripted.
  double lowest = 0.0;
  for (const Leg* leg : {&right, &left})
    for (const Eigen::Vector3d* p : {&leg->heel, &leg->big_toe, &leg->small_toe}) lowest = std::min(lowest, p->z());
  const Eigen::Vector3d lift(0, 0, P::kSoleClearance * H - lowest);
  auto put_leg = [&](const Leg& leg, int hip, int knee, int ankle, int big, int small, int heel) {
    J->col(hip) = leg.hip + lift;
    J->col(knee) = leg.knee + lift;
    J->col(ankle) = leg.ankle + lift;
    J->col(big) = leg.big_toe + lift;
    J->col(small) = leg.small_toe + lift;
    J->col(heel) = leg.heel + lift;
  };
  put_leg(right, kRHip, kRKnee, kRAnkle, kRBigToe, kRSmallToe, kRHeel);
  put_leg(left, kLHip, kLKnee, kLAnkle, kLBigToe, kLSmallToe, kLHeel);
  return lift;
}

/// The neck and the shoulder girdle's turn.
struct Trunk {
  Eigen::Vector3d neck;
  double shoulder_yaw;
  Eigen::Matrix3d shoulders;  // Yaw(shoulder_yaw)
};

/// Neck and shoulders into J: the trunk leans forward with speed; the shoulders
/// counter-rotate against the pelvis.
Trunk PutTrunk(double H, double phase, double amp, const Eigen::Vector3d& mid_hip, Eigen::Matrix3Xd* J) {
  const double lean = 0.06 * amp;
  const Eigen::Vector3d neck = mid_hip + P::kTrunk * H * Eigen::Vector3d(std::sin(lean), 0, std::cos(lean));
  J->col(kNeck) = neck;
  const double shoulder_yaw = -0.06 * amp * std::sin(phase);
  const Eigen::Matrix3d shoulders = Yaw(shoulder_yaw);
  const double half_shoulders = 0.5 * P::kShoulderWidth * H;
  J->col(kRShoulder) = neck + shoulders * Eigen::Vector3d(0, -half_shoulders, -P::kShoulderDrop * H);
  J->col(kLShoulder) = neck + shoulders * Eigen::Vector3d(0, half_shoulders, -P::kShoulderDrop * H);
  return {neck, shoulder_yaw, shoulders};
}

/// Unit directions of the upper arms and forearms.
struct ArmDirections {
  Eigen::Vector3d r_upper, r_lower, l_upper, l_lower;
};

/// Arms swing opposite to the leg of their side; the elbow bends more on the forward swing.
ArmDirections SwingArms(double phase, double amp, const Eigen::Matrix3d& shoulders) {
  auto swing_arm = [&](double arm_phase, double outward, Eigen::Vector3d* upper, Eigen::Vector3d* lower) {
    const double flex = -amp * 0.30 * std::sin(arm_phase);
    const double elbow = 0.12 + 0.25 * amp + 1.2 * std::max(0.0, flex);
    *upper = shoulders * LimbDirection(flex, 0.10 * outward);
    *lower = shoulders * LimbDirection(flex + elbow, 0.10 * outward);
  };
  ArmDirections arms;
  swing_arm(phase, -1.0, &arms.r_upper, &arms.r_lower);
  swing_arm(phase + kPi, 1.0, &arms.l_upper, &arms.l_lower);
  return arms;
}

/// Blends the right arm towards reaching `target` (body frame) by `weight` (clamped to 1).
void ReachRightArm(double H, const Eigen::Vector3d& shoulder, const Eigen::Vector3d& target, double weight,
                   ArmDirections* arms) {
  Eigen::Vector3d upper, lower;
  // The elbow bends down and out, as in a handshake.
  SolveTwoBone(shoulder, target, P::kUpperArm * H, P::kForearm * H, Eigen::Vector3d(0, -0.6, -1.0), &upper, &lower);
  const double w = std::min(1.0, weight);
  arms->r_upper = Blend(arms->r_upper, upper, w);
  arms->r_lower = Blend(arms->r_lower, lower, w);
}

/// Elbows and wrists into J, along the arm directions from the shoulders already there.
void PutArms(double H, const ArmDirections& arms, Eigen::Matrix3Xd* J) {
  J->col(kRElbow) = J->col(kRShoulder) + P::kUpperArm * H * arms.r_upper;
  J->col(kRWrist) = J->col(kRElbow) + P::kForearm * H * arms.r_lower;
  J->col(kLElbow) = J->col(kLShoulder) + P::kUpperArm * H * arms.l_upper;
  J->col(kLWrist) = J->col(kLElbow) + P::kForearm * H * arms.l_lower;
}

/// Head keypoints into J: a rigid set above the neck, turned by `head`. Offsets (fraction
/// of H: forward, left, up from the neck) put the nose at about 0.90 H, eyes at 0.936 H
/// and ears at 0.925 H standing height.
void PutHead(double H, const Eigen::Vector3d& neck, const Eigen::Matrix3d& head, Eigen::Matrix3Xd* J) {
  auto head_point = [&](double forward, double side, double up) {
    return Eigen::Vector3d(neck + H * (head * Eigen::Vector3d(forward, side, up)));
  };
  J->col(kNose) = head_point(0.055, 0.0, 0.073);
  J->col(kREye) = head_point(0.045, -0.018, 0.106);
  J->col(kLEye) = head_point(0.045, 0.018, 0.106);
  J->col(kREar) = head_point(-0.005, -0.045, 0.095);
  J->col(kLEar) = head_point(-0.005, 0.045, 0.095);
}

}  // namespace

Eigen::Matrix3Xd PoseBody25(double H, const BodyState& s, const ReachTarget* reach) {
  const double amp = std::max(0.0, s.gait_amplitude);
  const double phase = s.gait_phase;
  Eigen::Matrix3Xd J(3, 25);
  const Eigen::Vector3d mid_hip = PutLegs(H, phase, amp, &J);
  J.col(kMidHip) = mid_hip;
  const Trunk trunk = PutTrunk(H, phase, amp, mid_hip, &J);
  ArmDirections arms = SwingArms(phase, amp, trunk.shoulders);
  // World transform of the body frame (applied to the reach target in reverse).
  const Eigen::Matrix3d world_from_body = Yaw(s.heading);
  const Eigen::Vector3d origin(s.position.x(), s.position.y(), 0.0);
  if (reach != nullptr && reach->weight > 0.0) {
    ReachRightArm(H, J.col(kRShoulder), world_from_body.transpose() * (reach->point - origin), reach->weight, &arms);
  }
  PutArms(H, arms, &J);
  // The head turns with the shoulders plus its own yaw.
  PutHead(H, trunk.neck, Yaw(trunk.shoulder_yaw + s.head_yaw), &J);
  return (world_from_body * J).colwise() + origin;
}

}  // namespace tcap
