#pragma once
/// @file The hand pose regression backend (HandPoseRegressor) on MediaPipe's hand landmark
/// network: its metric world landmarks, fitted to the body model's hand (hand_pose_fit.h),
/// become the regression modality of the double-check NMS (Zhang et al., ICCV 2021,
/// Section 4.2, Eq. 2).
///
/// Why a fit and which network: the interface's regression is hand model parameters
/// (45 joint rotations and an orientation, HandRegression), which tcap projects through
/// its own hand at the body's 3D wrist (regressed_hand.h); a second keypoint network
/// gives no parameters, so the landmarks must be fitted to the model in any case. The two
/// modalities fail independently only in part when they share one network: the keypoints
/// are its 2D pixels, the regression its 3D world landmarks seen through the body's wrist.
/// HandBackends shares one HandLandmarkNetwork (one set of passes per crop); give the
/// regressor another network (handlandmark-lite beside -full) for more independent
/// modalities, at 1.6 x the cost (per pass, 2 threads, loaded machine: full 29 ms, lite 17).
///
/// Chirality: the regressor built for `side` fits that side's model hand (a left hand's
/// landmarks fit a right model hand badly, so zeta drops); in addition, where the
/// handedness output gives `side` less than min_side_probability, it returns the
/// no-hand regression (zero pose and orientation), as the synthetic regressor does for a
/// crop without its hand.

#include "common/body_model/body_model.h"
#include "edge/bootstrap/part_backends.h"
#include "edge/detectors/hand_landmark_network.h"
#include "edge/detectors/hand_pose_fit.h"

namespace tcap {

/// When the regressor believes its crop.
struct HandRegressorOptions {
  double min_hand_score = 0.5;  ///< hand presence below this: no-hand regression
  /// The handedness's probability of the requested side below this: no-hand regression.
  double min_side_probability = 0.2;
  HandPoseFitOptions fit;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// HandPoseRegressor over a HandLandmarkNetwork and a body model's hands.
class HandLandmarkPoseRegressor : public HandPoseRegressor {
 public:
  /// `network` and `model` must outlive the regressor.
  /// @throws std::invalid_argument for invalid options or a model without hand keypoints.
  HandLandmarkPoseRegressor(HandLandmarkNetwork& network, const BodyModel& model, HandRegressorOptions options = {});
  /// @throws std::invalid_argument for a face `side` or an unusable frame.image.
  HandRegression Regress(const ViewFrame& frame, const PixelBox& crop, BodyPart side) override;

 private:
  HandLandmarkNetwork& network_;
  const BodyModel& model_;
  HandRegressorOptions options_;
};

}  // namespace tcap
