#pragma once
/// @file The two-stage fit of one person in one frame (Zhang et al., ICCV 2021, Section 5).
///  Stage 1 (Eq. 4): body pose and shape from the tracked 3D skeleton,
///    E_body = l_b3d E_b3d + l_pri E_pri + l_beta E_beta, warm-started from the previous
///    frame; then the hand poses are set from the regression of the view with the highest
///    zeta + xi (finger articulation and the wrist's orientation).
///  Stage 2 (Eq. 5): the total optimisation,
///    E = l_b3d E_b3d + l_h2d E_h2d + l_f2d E_f2d + l_pri E_pri + l_beta E_beta
///        + l_th E_theta_h + l_eps E_eps,
///    with E_h2d = sum_c (zeta^c + xi^c) / 2 e_h2d^c over the views where the hand was
///    retained, plus anatomical joint limits and temporal smoothness.
/// Both stages are Levenberg-Marquardt solves in Ceres with analytic Jacobians.

#include <optional>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "fusion/fitting/fitting_options.h"
#include "fusion/fitting/model_state.h"

namespace tcap {

/// What one person's fit takes.
struct PersonFitInput {
  const Skeleton3D* skeleton = nullptr;            ///< BODY_25, world metres (required)
  std::vector<const PartObservation*> parts;       ///< this person's hands and face, any views
  const BodyModelParams* previous = nullptr;       ///< last frame's fit, or null for a new person
};

/// What it gives back.
struct PersonFitResult {
  BodyModelParams params;
  double stage1_ms = 0.0;
  double stage2_ms = 0.0;
  double final_cost = 0.0;   ///< Ceres cost at the end of the last stage run
  int hand_views = 0;        ///< hand observations used in stage 2 (both sides)
  int left_hand_views = 0;   ///< of those, left hands
  int face_views = 0;        ///< face observations used in stage 2
};

/// Fits one person at a time; reusable across people and frames (holds the model states),
/// not thread-safe: one instance per thread.
class PersonFitter {
 public:
  /// `model` and `cameras` must outlive the fitter.
  /// @throws std::invalid_argument for invalid options or a model without BODY_25 keypoints.
  PersonFitter(const BodyModel& model, const std::vector<Camera>& cameras, const FittingOptions& options);

  /// @throws std::invalid_argument when the skeleton is missing or not BODY_25, or a part
  /// observation names a view outside the rig or has the wrong keypoint count.
  PersonFitResult Fit(const PersonFitInput& input);

 private:
  void RunStage1(const Skeleton3D& skeleton, const BodyModelParams* previous, PersonFitResult* result);
  void InitialiseHands(const std::vector<const PartObservation*>& parts, const BodyModelParams* previous,
                       BodyModelParams* params) const;
  void RunStage2(const PersonFitInput& input, const BodyModelParams& hand_target, PersonFitResult* result);

  const BodyModel& model_;
  const std::vector<Camera>& cameras_;
  FittingOptions options_;
  // Point index of each keypoint set in total_state_; declared before the states, whose
  // construction sets them.
  int left_hand_offset_ = -1, right_hand_offset_ = -1, face_offset_ = -1;
  ModelState body_state_;   // BODY_25 keypoints only
  ModelState total_state_;  // BODY_25, both hands, face
};

}  // namespace tcap
