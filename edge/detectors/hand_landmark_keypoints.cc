#include "edge/detectors/hand_landmark_keypoints.h"

#include <opencv2/core.hpp>
#include <stdexcept>

namespace tcap {

void HandKeypointOptions::Validate() const {
  if (!(min_hand_score >= 0 && min_hand_score <= 1)) {
    throw std::invalid_argument("HandKeypointOptions.min_hand_score must be in [0, 1]");
  }
}

Eigen::Matrix3Xd HandKeypointMatrix(const HandLandmarks& landmarks, int width, int height, double min_hand_score) {
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, 21);
  if (landmarks.score < min_hand_score) return out;
  for (int k = 0; k < 21; ++k) {
    const double x = landmarks.image(0, k), y = landmarks.image(1, k);
    const bool inside = x >= -0.5 && y >= -0.5 && x < width - 0.5 && y < height - 0.5;
    out.col(k) << x, y, inside ? landmarks.score : 0.0;
  }
  return out;
}

HandLandmarkKeypointDetector::HandLandmarkKeypointDetector(HandLandmarkNetwork& network, HandKeypointOptions options)
    : network_(network), options_(options) {
  options_.Validate();
}

Eigen::Matrix3Xd HandLandmarkKeypointDetector::Detect(const ViewFrame& frame, const PixelBox& crop) {
  const HandLandmarks landmarks = network_.Run(frame, crop);
  return HandKeypointMatrix(landmarks, frame.image->cols, frame.image->rows, options_.min_hand_score);
}

Eigen::Matrix3Xd HandLandmarkKeypointDetector::DetectInBox(const ViewFrame& frame, const DetectedBox& box) {
  if (box.angle) network_.HintAngle(frame, box.box, *box.angle);
  return Detect(frame, box.box);
}

}  // namespace tcap
