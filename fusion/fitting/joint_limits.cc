#include "fusion/fitting/joint_limits.h"

#include "common/body_model/smplx_layout.h"

namespace tcap {
namespace {

std::vector<JointLimit> MakeLimits() {
  using smplx::kLeftHandFirstJoint;
  using smplx::kRightHandFirstJoint;
  std::vector<JointLimit> limits;
  // Knees flex about +x (the shank swings backwards).
  for (int knee : {smplx::kLeftKnee, smplx::kRightKnee}) {
    limits.push_back({knee, Eigen::Vector3d(-0.1, -0.3, -0.3), Eigen::Vector3d(2.6, 0.3, 0.3)});
  }
  // Elbows flex about y (forearm forwards: -y for the left arm along +x, +y for the right);
  // forearm twist about the bone axis x is free within pronation/supination.
  limits.push_back({smplx::kLeftElbow, Eigen::Vector3d(-1.6, -2.7, -0.4), Eigen::Vector3d(1.6, 0.1, 0.4)});
  limits.push_back({smplx::kRightElbow, Eigen::Vector3d(-1.6, -0.1, -0.4), Eigen::Vector3d(1.6, 2.7, 0.4)});
  // Fingers (index, middle, pinky, ring: the first 12 joints of a hand) flex about z
  // towards the palm (-z on the left hand, +z on the right); the proximal joint also
  // spreads sideways (y).
  for (int side = 0; side < 2; ++side) {
    const int first = side == 0 ? kLeftHandFirstJoint : kRightHandFirstJoint;
    const double sign = side == 0 ? -1.0 : 1.0;
    for (int i = 0; i < 12; ++i) {
      const bool proximal = i % 3 == 0;
      const double spread = proximal ? 0.45 : 0.15;
      const double flex_lo = sign < 0 ? -2.0 : -0.35, flex_hi = sign < 0 ? 0.35 : 2.0;
      limits.push_back({first + i, Eigen::Vector3d(-0.3, -spread, flex_lo), Eigen::Vector3d(0.3, spread, flex_hi)});
    }
  }
  return limits;
}

}  // namespace

const std::vector<JointLimit>& AnatomicalJointLimits() {
  static const std::vector<JointLimit> limits = MakeLimits();
  return limits;
}

}  // namespace tcap
