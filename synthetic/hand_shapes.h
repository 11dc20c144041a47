#pragma once
/// @file Hand poses for the synthetic world, built from per-finger flexion in the SMPL-X
/// hand layout (15 joints, index, middle, pinky, ring, thumb). In the model frame a hand
/// in the T-pose points along its arm (+x left, -x right) with the palm down; fingers
/// flex towards the palm: about -z on the left hand and +z on the right.

#include <Eigen/Core>
#include <array>

namespace tcap {

/// Flexion of each finger (rad at the proximal joint; the middle and distal joints
/// follow at 1.1 and 0.8 of it), thumb first, and the spread of the four fingers (rad).
struct FingerFlexion {
  std::array<double, 5> flex{};  ///< thumb, index, middle, ring, pinky
  double spread = 0.0;           ///< fan-out of the four fingers at their proximal joints
};

/// Named shapes the gestures use.
FingerFlexion OpenHand();        ///< fingers straight, slightly spread
FingerFlexion RelaxedHand();     ///< the natural resting curl
FingerFlexion Fist();            ///< all fingers curled, thumb over them
FingerFlexion PointingHand();    ///< index straight, the rest curled
/// `fingers_up` of 0..5 fingers extended in counting order (index, middle, ring, pinky, thumb).
FingerFlexion CountingHand(int fingers_up);
/// Linear blend (0 = a, 1 = b).
FingerFlexion Blend(const FingerFlexion& a, const FingerFlexion& b, double t);

/// The 45 SMPL-X hand parameters of a shape for the left (`left` true) or right hand.
Eigen::Matrix<double, 45, 1> HandPose(const FingerFlexion& shape, bool left);

/// The pose of the other hand that looks the same mirrored through the body's sagittal
/// plane (x -> -x): axis-angle (a, b, c) -> (a, -b, -c) per joint.
Eigen::Matrix<double, 45, 1> MirrorHandPose(const Eigen::Matrix<double, 45, 1>& pose);

}  // namespace tcap
