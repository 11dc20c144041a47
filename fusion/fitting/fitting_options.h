#pragma once
/// @file Options of the two-stage total fitting (Zhang et al., ICCV 2021, Section 5,
/// Eqs. 4 and 5). Weights multiply squared residuals in metres (3D terms), pixels (2D
/// terms) and radians or unitless coefficients (regularisers); defaults are the paper's.

namespace tcap {

/// Weights and solver settings of the two-stage fit. Every threshold lives here.
struct FittingOptions {
  // Eq. 4 and 5 weights [paper].
  double body_3d_weight = 10.0;          ///< l_b3d, per squared metre of 3D keypoint error
  double hand_2d_weight = 1e-4;          ///< l_h2d, per squared pixel, times (zeta + xi) / 2 per view
  double face_2d_weight = 3e-4;          ///< l_f2d, per squared pixel
  double pose_prior_weight = 0.01;       ///< l_pri, per squared radian of body, jaw and eye rotation
  double hand_prior_weight = 0.01;       ///< l_th, per squared radian from the stage-1 hand pose
  double shape_prior_weight = 0.01;      ///< l_beta, per squared shape coefficient
  double expression_prior_weight = 0.01; ///< l_eps, per squared expression coefficient
  // Not in the paper's equations.
  /// Temporal smoothness, per squared radian (pose) or metre (translation) of change from
  /// the previous frame's fit, and per squared shape coefficient of change: a person's shape
  /// does not change, so it is held more firmly.
  double temporal_pose_weight = 1e-3;
  double temporal_shape_weight = 1.0;
  /// Anatomical joint limits (knees, elbows, fingers), per squared radian beyond the limit.
  double joint_limit_weight = 10.0;
  /// 2D residuals beyond this many pixels are down-weighted (Huber): detector outliers.
  double huber_pixels = 10.0;
  /// 3D body keypoints with confidence below this are not fitted.
  double min_body_confidence = 0.05;
  /// 2D part keypoints with confidence below this are not fitted.
  double min_part_confidence = 0.05;
  /// Hand observations with (zeta + xi) / 2 below this are not used.
  double min_hand_score = 0.05;

  // Solver.
  int stage1_iterations = 10;  ///< Levenberg-Marquardt iterations of stage 1
  int stage2_iterations = 20;  ///< of stage 2 [paper: 20 Gauss-Newton iterations]
  /// Stage 2 on or off (off = stage 1 only: body from the skeleton, hands from regression).
  bool run_stage2 = true;
  /// Where stage 1 takes the hand pose from: the best view's regression (the paper) or
  /// the model's hand mean (the "keypoints only" ablation).
  bool hands_from_regression = true;
  /// Use the 2D hand keypoints in stage 2 (off = the "regression only" ablation).
  bool use_hand_keypoints = true;
  bool use_face_landmarks = true;
  /// People fitted in parallel; 0 = one thread per hardware core.
  int threads = 0;

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

}  // namespace tcap
