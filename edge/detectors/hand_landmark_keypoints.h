#pragma once
/// @file The 21-keypoint hand backend (HandKeypointDetector) on MediaPipe's hand landmark
/// network (hand_landmark_network.h): the keypoint modality of the double-check NMS
/// (Zhang et al., ICCV 2021, Section 4.2). Chirality invariant, as the interface asks: the
/// network's handedness output is not used here.

#include "edge/bootstrap/part_backends.h"
#include "edge/detectors/hand_landmark_network.h"

namespace tcap {

/// When a crop counts as showing a hand.
struct HandKeypointOptions {
  /// Below this hand presence probability the crop gives no keypoints (all confidence 0).
  double min_hand_score = 0.5;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// HandKeypointDetector: keypoints in image pixels; every keypoint's confidence is the hand
/// presence probability (the network has no per-keypoint score), 0 for keypoints outside
/// the image.
class HandLandmarkKeypointDetector : public HandKeypointDetector {
 public:
  /// `network` (possibly shared with a HandLandmarkPoseRegressor) must outlive the detector.
  HandLandmarkKeypointDetector(HandLandmarkNetwork& network, HandKeypointOptions options = {});
  /// @throws std::invalid_argument when frame.image is null or not 8-bit.
  Eigen::Matrix3Xd Detect(const ViewFrame& frame, const PixelBox& crop) override;
  /// Detect() with the crop turned by box.angle where known (HandLandmarkNetwork::HintAngle).
  Eigen::Matrix3Xd DetectInBox(const ViewFrame& frame, const DetectedBox& box) override;

 private:
  HandLandmarkNetwork& network_;
  HandKeypointOptions options_;
};

/// The 3 x 21 keypoint matrix of `landmarks` (see HandLandmarkKeypointDetector) for an
/// image of `width` x `height`.
Eigen::Matrix3Xd HandKeypointMatrix(const HandLandmarks& landmarks, int width, int height, double min_hand_score);

}  // namespace tcap
