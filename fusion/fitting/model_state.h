#pragma once
/// @file The parameters of one person during a fit, and the model points evaluated once
/// per Ceres evaluation point (ceres::EvaluationCallback), so every residual block reads
/// positions and Jacobians from one shared evaluation instead of posing the model again.

#include <ceres/evaluation_callback.h>

#include <Eigen/Core>
#include <vector>

#include "common/body_model/model_point_evaluator.h"

namespace tcap {

/// One parameter block of the flat parameter vector: where it starts and how long it is.
struct ParameterBlockSpan {
  int offset = 0;
  int size = 0;
};

/// Owns the flat parameter vector (smplx::kParamCount) whose sub-blocks are Ceres's
/// parameter blocks: the translation, one block per joint rotation, the shape and the
/// expression coefficients.
class ModelState : public ceres::EvaluationCallback {
 public:
  ModelState(const BodyModel& model, std::vector<ModelPoint> points);

  double* params() { return params_.data(); }
  const double* params() const { return params_.data(); }
  double* Block(const ParameterBlockSpan& span) { return params_.data() + span.offset; }
  static ParameterBlockSpan Transl() { return {smplx::kTranslOffset, 3}; }
  static ParameterBlockSpan JointRotation(int joint) { return {smplx::kPoseOffset + 3 * joint, 3}; }
  static ParameterBlockSpan Betas() { return {smplx::kBetasOffset, smplx::kShapeCount}; }
  static ParameterBlockSpan Expression() { return {smplx::kExpressionOffset, smplx::kExpressionCount}; }

  /// The parameter blocks that move point i: translation, the rotations of its joint
  /// chain, the shape and (when it depends on it) the expression.
  const std::vector<ParameterBlockSpan>& BlocksOf(int point) const { return blocks_[point]; }

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;
  /// Evaluates now (outside a solve), e.g. to read the final positions.
  void EvaluateNow(bool with_jacobian);

  const Eigen::Matrix3Xd& positions() const { return positions_; }
  const ModelPointEvaluator::Jacobian& jacobian() const { return jacobian_; }
  int point_count() const { return evaluator_.point_count(); }

 private:
  ModelPointEvaluator evaluator_;
  Eigen::Matrix<double, smplx::kParamCount, 1> params_ = Eigen::Matrix<double, smplx::kParamCount, 1>::Zero();
  std::vector<std::vector<ParameterBlockSpan>> blocks_;
  Eigen::Matrix3Xd positions_;
  ModelPointEvaluator::Jacobian jacobian_;
  bool have_jacobian_ = false;
};

}  // namespace tcap
