#include "fusion/fitting/fitting_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

void RequireNonNegative(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("FittingOptions.") + field + " must be finite and >= 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

void FittingOptions::Validate() const {
  RequireNonNegative(body_3d_weight, "body_3d_weight");
  RequireNonNegative(hand_2d_weight, "hand_2d_weight");
  RequireNonNegative(face_2d_weight, "face_2d_weight");
  RequireNonNegative(pose_prior_weight, "pose_prior_weight");
  RequireNonNegative(hand_prior_weight, "hand_prior_weight");
  RequireNonNegative(shape_prior_weight, "shape_prior_weight");
  RequireNonNegative(expression_prior_weight, "expression_prior_weight");
  RequireNonNegative(temporal_pose_weight, "temporal_pose_weight");
  RequireNonNegative(temporal_shape_weight, "temporal_shape_weight");
  RequireNonNegative(joint_limit_weight, "joint_limit_weight");
  RequireNonNegative(min_body_confidence, "min_body_confidence");
  RequireNonNegative(min_part_confidence, "min_part_confidence");
  RequireNonNegative(min_hand_score, "min_hand_score");
  if (!(body_3d_weight > 0)) throw std::invalid_argument("FittingOptions.body_3d_weight must be > 0");
  if (!(huber_pixels > 0)) throw std::invalid_argument("FittingOptions.huber_pixels must be > 0");
  if (stage1_iterations < 1) throw std::invalid_argument("FittingOptions.stage1_iterations must be >= 1");
  if (stage2_iterations < 0) throw std::invalid_argument("FittingOptions.stage2_iterations must be >= 0");
  if (threads < 0) throw std::invalid_argument("FittingOptions.threads must be >= 0");
}

}  // namespace tcap
