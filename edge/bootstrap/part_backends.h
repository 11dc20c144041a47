#pragma once
/// @file The networks the edge runs on hand and face crops, as interfaces (Zhang et al.,
/// ICCV 2021, Section 4): a hand detector inside RoI_alpha, a 21-keypoint hand detector
/// (chirality invariant), a hand pose regressor (chirality specific) and a 68-landmark face
/// detector. The synthetic world provides backends with explicit error models
/// (synthetic_part_backends.h); real networks implement the same interfaces.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "common/parts/part_observation.h"

namespace cv {
class Mat;
}

namespace tcap {

/// The image a backend looks at: one camera's frame. `image` may be null for backends
/// that do not need pixels (the synthetic ones).
struct ViewFrame {
  int frame = 0;
  int view = 0;
  const cv::Mat* image = nullptr;
};

/// A detected box with the detector's confidence in [0, 1].
struct DetectedBox {
  PixelBox box;
  double score = 0.0;
  /// The turn of the box's crop (radians, CropTransform's sense) that puts the hand upright,
  /// where the detector knows it (the palm's wrist -> middle-finger keypoints, a tracked
  /// hand's landmarks); the landmark network then crops at it (hand_landmark_network.h).
  std::optional<double> angle;
};

/// The crop turn (DetectedBox::angle) that makes `direction` (image pixels, e.g. wrist ->
/// middle-finger MCP, or elbow -> wrist) point up; nothing for a direction under 1e-6 px.
inline std::optional<double> AngleToUpright(const Eigen::Vector2d& direction) {
  if (direction.norm() < 1e-6) return std::nullopt;
  return std::atan2(direction.x(), -direction.y());
}

/// Finds hands inside a region (RoI_alpha): tight boxes (RoI_beta), possibly none or several.
class HandDetector {
 public:
  virtual ~HandDetector() = default;
  virtual std::vector<DetectedBox> Detect(const ViewFrame& frame, const PixelBox& roi) = 0;
  /// Whether the last Detect() searched its RoI. A tracking detector skips RoIs whose
  /// search is not due (hand_tracking.h); an empty answer then means "not looked", and the
  /// caller's fallback to the RoI itself should not run either.
  virtual bool SearchedLastRoi() const { return true; }
};

/// 21 hand keypoints in a crop (OpenPose hand order): 3 x 21 of pixel x, y, confidence
/// (0 = not found). Chirality invariant: it does not know which hand it sees.
class HandKeypointDetector {
 public:
  virtual ~HandKeypointDetector() = default;
  virtual Eigen::Matrix3Xd Detect(const ViewFrame& frame, const PixelBox& crop) = 0;
  /// Detect() on a box a hand detector gave: a backend that turns its crop uses box.angle
  /// where known (the default ignores it).
  virtual Eigen::Matrix3Xd DetectInBox(const ViewFrame& frame, const DetectedBox& box) { return Detect(frame, box.box); }
};

/// Hand pose regression of a crop by the regressor built for `side` (kLeftHand or kRightHand).
class HandPoseRegressor {
 public:
  virtual ~HandPoseRegressor() = default;
  virtual HandRegression Regress(const ViewFrame& frame, const PixelBox& crop, BodyPart side) = 0;
};

/// A face found in a region: its box and 68 landmarks (3 x 68: pixel x, y, confidence).
struct FaceDetection {
  PixelBox box;
  Eigen::Matrix3Xd landmarks;
};

/// Finds the face inside a region (RoI_alpha of the head), if any.
class FaceLandmarkDetector {
 public:
  virtual ~FaceLandmarkDetector() = default;
  virtual std::optional<FaceDetection> Detect(const ViewFrame& frame, const PixelBox& roi) = 0;
};

/// The backends one edge uses; all required.
struct PartBackends {
  HandDetector* hands = nullptr;
  HandKeypointDetector* hand_keypoints = nullptr;
  HandPoseRegressor* hand_regressor = nullptr;
  FaceLandmarkDetector* faces = nullptr;
};

}  // namespace tcap
