#include "fusion/fitting/model_state.h"

namespace tcap {

ModelState::ModelState(const BodyModel& model, std::vector<ModelPoint> points) : evaluator_(model, std::move(points)) {
  blocks_.resize(evaluator_.point_count());
  for (int i = 0; i < evaluator_.point_count(); ++i) {
    blocks_[i].push_back(Transl());
    for (int j : evaluator_.PoseJoints(i)) blocks_[i].push_back(JointRotation(j));
    blocks_[i].push_back(Betas());
    if (evaluator_.DependsOnExpression(i)) blocks_[i].push_back(Expression());
  }
}

void ModelState::PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) {
  if (!new_evaluation_point && (have_jacobian_ || !evaluate_jacobians)) return;
  EvaluateNow(evaluate_jacobians);
}

void ModelState::EvaluateNow(bool with_jacobian) {
  evaluator_.Evaluate(params_.data(), &positions_, with_jacobian ? &jacobian_ : nullptr);
  have_jacobian_ = with_jacobian;
}

}  // namespace tcap
