#pragma once
/// @file The parameters of one person during a fit, grouped into Ceres parameter blocks,
/// and the model points evaluated once per Ceres evaluation point (ceres::EvaluationCallback)
/// so every residual block reads positions and Jacobians from one shared evaluation.
///
/// Blocks are kinematic segments (the root, the spine, each leg, each arm, the neck and
/// head, the jaw and eyes, each finger, the shape, the expression) rather than single
/// joints: a hand keypoint then touches 5 blocks instead of 12, which keeps Ceres's
/// block-sparse normal equations cheap (their cost grows with the square of the blocks
/// each residual touches).

#include <ceres/evaluation_callback.h>

#include <Eigen/Core>
#include <vector>

#include "common/body_model/model_point_evaluator.h"

namespace tcap {

/// One parameter block: entries of the flat parameter vector (smplx::kParamCount).
struct ParameterSegment {
  std::vector<int> entries;  ///< flat indices, in block order
};

/// Owns the parameter blocks of one person and the shared model evaluation.
class ModelState : public ceres::EvaluationCallback {
 public:
  ModelState(const BodyModel& model, std::vector<ModelPoint> points);

  /// The segments (the same for every state).
  static const std::vector<ParameterSegment>& Segments();
  /// The segment holding a flat entry.
  static int SegmentOfEntry(int entry);

  void SetParams(const BodyModelParams& params);
  BodyModelParams Params() const;
  /// Ceres's parameter block of segment s.
  double* SegmentBlock(int s) { return storage_.data() + segment_offset_[s]; }

  /// The segments that move point i (its joint chain, the root, the shape and, when it
  /// depends on it, the expression), ascending.
  const std::vector<int>& SegmentsOf(int point) const { return segments_of_point_[point]; }

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

  const Eigen::Matrix3Xd& positions() const { return positions_; }
  /// d positions / d flat parameters (3N x kParamCount).
  const ModelPointEvaluator::Jacobian& jacobian() const { return jacobian_; }
  int point_count() const { return evaluator_.point_count(); }

 private:
  ModelPointEvaluator evaluator_;
  std::vector<double> storage_;  // the segments' values back to back
  std::vector<int> segment_offset_;
  std::vector<std::vector<int>> segments_of_point_;
  Eigen::Matrix<double, smplx::kParamCount, 1> flat_;
  Eigen::Matrix3Xd positions_;
  ModelPointEvaluator::Jacobian jacobian_;
  bool have_jacobian_ = false;
};

}  // namespace tcap
