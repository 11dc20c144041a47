#include "edge/detectors/hand_landmark_regressor.h"

#include <stdexcept>

namespace tcap {

void HandRegressorOptions::Validate() const {
  if (!(min_hand_score >= 0 && min_hand_score <= 1))
    throw std::invalid_argument("HandRegressorOptions.min_hand_score must be in [0, 1]");
  if (!(min_side_probability >= 0 && min_side_probability <= 1)) {
    throw std::invalid_argument("HandRegressorOptions.min_side_probability must be in [0, 1]");
  }
  fit.Validate();
}

HandLandmarkPoseRegressor::HandLandmarkPoseRegressor(HandLandmarkNetwork& network, const BodyModel& model,
                                                     HandRegressorOptions options)
    : network_(network), model_(model), options_(options) {
  options_.Validate();
  if (model.keypoints().left_hand.size() != 21 || model.keypoints().right_hand.size() != 21) {
    throw std::invalid_argument("HandLandmarkPoseRegressor: model '" + model.name() + "' has no hand keypoints");
  }
}

HandRegression HandLandmarkPoseRegressor::Regress(const ViewFrame& frame, const PixelBox& crop, BodyPart side) {
  if (side == BodyPart::kFace) throw std::invalid_argument("HandLandmarkPoseRegressor::Regress: side must be a hand");
  const HandLandmarks landmarks = network_.Run(frame, crop);
  const double side_probability = side == BodyPart::kRightHand ? landmarks.right_hand : 1.0 - landmarks.right_hand;
  if (landmarks.score < options_.min_hand_score || side_probability < options_.min_side_probability)
    return HandRegression{};
  return FitHandPose(model_, side == BodyPart::kLeftHand, landmarks.world, options_.fit).regression;
}

}  // namespace tcap
