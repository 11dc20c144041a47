#pragma once
/// @file BODY_25 joint indices (OpenPose's order, FORMAT.md 1.1; Body25Layout() names them)
/// for code that reads particular joints of BODY_25 skeletons and detections.

namespace tcap::body25 {

enum Joint : int {
  kNose = 0, kNeck = 1, kRShoulder = 2, kRElbow = 3, kRWrist = 4, kLShoulder = 5, kLElbow = 6,
  kLWrist = 7, kMidHip = 8, kRHip = 9, kRKnee = 10, kRAnkle = 11, kLHip = 12, kLKnee = 13,
  kLAnkle = 14, kREye = 15, kLEye = 16, kREar = 17, kLEar = 18, kLBigToe = 19, kLSmallToe = 20,
  kLHeel = 21, kRBigToe = 22, kRSmallToe = 23, kRHeel = 24,
};

/// The head's keypoints: nose, eyes and ears.
inline constexpr int kHeadJoints[] = {kNose, kREye, kLEye, kREar, kLEar};

/// Whether `joint` is one of kHeadJoints.
constexpr bool IsHeadJoint(int joint) {
  for (int h : kHeadJoints)
    if (h == joint) return true;
  return false;
}

}  // namespace tcap::body25
