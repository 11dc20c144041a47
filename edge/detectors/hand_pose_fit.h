#pragma once
/// @file The hand pose regression modality from 21 metric 3D hand landmarks (MediaPipe's
/// "world landmarks", Zhang et al., "MediaPipe Hands", 2020): a small least-squares fit of
/// the body model's hand (SMPL-X hand joints, Pavlakos et al. 2019) to them, giving what a
/// hand pose regressor returns (part_observation.h HandRegression: 45 absolute hand joint
/// rotations and the hand's orientation in the camera frame).
///
/// Minimised over the orientation w (axis-angle) and the hand pose theta (45):
///   sum_k |(p_k - p_0)(w, theta) - s (q_k - q_0)|^2 + lambda^2 |theta - theta_mean|^2,
/// p the model's 21 hand keypoints (wrist-relative, mean shape, every body joint at rest so
/// the wrist frame is the global orientation), q the landmarks, s the ratio of the model's
/// to the landmarks' summed bone lengths (the model cannot change its hand size; the pose
/// is what we want), theta_mean the model's hand mean (a prior that keeps fingers the
/// landmarks do not constrain well, e.g. twist, near a relaxed hand). Levenberg-Marquardt
/// on the analytic Jacobians of ModelPointEvaluator, started from the Kabsch rotation of
/// the palm points (wrist and the four finger MCPs) with the mean pose.

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "common/parts/part_observation.h"

namespace tcap {

/// Fit settings.
struct HandPoseFitOptions {
  int iterations = 15;            ///< Levenberg-Marquardt iterations at most
  double prior_weight = 0.01;     ///< lambda: metres of keypoint error one radian from the mean costs as much as
  double initial_damping = 1e-4;  ///< LM damping, relative to the mean diagonal of J^T J
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// What the fit found.
struct HandPoseFit {
  HandRegression regression;
  double rms_error_m = 0.0;  ///< keypoint RMS residual after the fit (model scale, metres)
};

/// Fits `model`'s left or right hand to `landmarks` (3 x 21, OpenPose/MediaPipe hand order,
/// metres, in camera-aligned axes: x right, y down, z away from the camera).
/// @throws std::invalid_argument when landmarks is not 3 x 21 or the model has no hand keypoints.
HandPoseFit FitHandPose(const BodyModel& model, bool left, const Eigen::Matrix3Xd& landmarks,
                        const HandPoseFitOptions& options = {});

}  // namespace tcap
