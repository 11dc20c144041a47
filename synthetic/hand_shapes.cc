#include "synthetic/hand_shapes.h"

#include <algorithm>

namespace tcap {
namespace {

// Position of each finger (thumb, index, middle, ring, pinky) in the SMPL-X hand order
// (index, middle, pinky, ring, thumb), in units of 3 joints.
constexpr std::array<int, 5> kSmplxFingerSlot = {4, 0, 1, 3, 2};

}  // namespace

FingerFlexion OpenHand() { return {{0.0, 0.0, 0.0, 0.0, 0.0}, 0.12}; }
FingerFlexion RelaxedHand() { return {{0.15, 0.25, 0.3, 0.35, 0.4}, 0.05}; }
FingerFlexion Fist() { return {{0.6, 1.45, 1.5, 1.5, 1.45}, 0.0}; }
FingerFlexion PointingHand() { return {{0.6, 0.0, 1.45, 1.5, 1.45}, 0.0}; }

FingerFlexion CountingHand(int fingers_up) {
  FingerFlexion f = Fist();
  const int order[5] = {1, 2, 3, 4, 0};  // index, middle, ring, pinky, thumb
  for (int i = 0; i < std::clamp(fingers_up, 0, 5); ++i) f.flex[order[i]] = 0.0;
  f.spread = fingers_up >= 2 ? 0.12 : 0.0;
  return f;
}

FingerFlexion Blend(const FingerFlexion& a, const FingerFlexion& b, double t) {
  FingerFlexion out;
  for (int i = 0; i < 5; ++i) out.flex[i] = (1 - t) * a.flex[i] + t * b.flex[i];
  out.spread = (1 - t) * a.spread + t * b.spread;
  return out;
}

Eigen::Matrix<double, 45, 1> HandPose(const FingerFlexion& shape, bool left) {
  Eigen::Matrix<double, 45, 1> pose = Eigen::Matrix<double, 45, 1>::Zero();
  const double flex_sign = left ? -1.0 : 1.0;
  constexpr double kFollow[3] = {1.0, 1.1, 0.8};
  // Spread fans index and pinky outward (about y), middle and ring a little.
  constexpr double kSpreadShare[5] = {0.0, 1.0, 0.2, -0.4, -1.0};
  for (int finger = 0; finger < 5; ++finger) {
    const int first = 3 * kSmplxFingerSlot[finger];
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      if (finger == 0) {
        // The thumb curls across the palm: about an axis between the hand's long axis and z.
        w = shape.flex[0] * kFollow[k] * Eigen::Vector3d(0.35, 0.25 * flex_sign, 0.9 * flex_sign).normalized();
      } else {
        w.z() = flex_sign * shape.flex[finger] * kFollow[k];
        if (k == 0) w.y() = flex_sign * shape.spread * kSpreadShare[finger];
      }
      pose.segment<3>(3 * (first + k)) = w;
    }
  }
  return pose;
}

Eigen::Matrix<double, 45, 1> MirrorHandPose(const Eigen::Matrix<double, 45, 1>& pose) {
  Eigen::Matrix<double, 45, 1> out = pose;
  for (int j = 0; j < 15; ++j) {
    out(3 * j + 1) = -pose(3 * j + 1);
    out(3 * j + 2) = -pose(3 * j + 2);
  }
  return out;
}

}  // namespace tcap
