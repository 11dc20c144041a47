#pragma once
/// @file The fast path of the body model for fitting: positions of a chosen set of model
/// points (joints, keypoints, landmarks) and their analytic Jacobians with respect to the
/// flat parameter vector (smplx::kParamCount), without skinning the whole mesh.
///
/// For a point attached to joint k, p = o_k + A_k q, and for a rotation w_j of an ancestor
/// j of k, dp/dw_j = -[p - o_j]_x A_parent(j) J_l(w_j), with J_l the left Jacobian of SO(3).
/// A vertex point sums this over its skinning influences. Pose correctives are left out
/// here (they move surface points by millimetres); the full mesh in BodyModel::Pose has them.

#include <Eigen/Core>
#include <vector>

#include "common/body_model/body_model.h"

namespace tcap {

/// Evaluates a fixed list of model points. Construction resolves the points against the
/// model once; Evaluate() is then allocation-free for a given instance.
class ModelPointEvaluator {
 public:
  using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, smplx::kParamCount, Eigen::RowMajor>;

  /// @throws std::invalid_argument when a point names a joint or vertex the model lacks,
  /// or has no joint and no vertices.
  ModelPointEvaluator(const BodyModel& model, std::vector<ModelPoint> points);

  int point_count() const { return static_cast<int>(points_.size()); }
  /// The joints whose rotations move point i (its influences and all their ancestors),
  /// sorted ascending: the only nonzero pose columns of its Jacobian rows.
  const std::vector<int>& PoseJoints(int i) const { return pose_joints_[i]; }
  /// Whether point i moves with the expression coefficients.
  bool DependsOnExpression(int i) const { return depends_on_expression_[i]; }

  /// Positions (3 x N) and, when `jacobian` is not null, d position / d params
  /// (3N x kParamCount, rows 3 i + a). `params` has smplx::kParamCount values. The
  /// Jacobian must not be modified between calls with the same matrix (the evaluator
  /// zeroes it once and then rewrites only each point's own columns).
  void Evaluate(const double* params, Eigen::Matrix3Xd* positions, Jacobian* jacobian);

 private:
  struct Resolved {
    std::vector<int> vertices;
    std::vector<double> vertex_weights;
    std::vector<SkinInfluence> influences;  // per vertex, flattened (joint, weight * vertex weight)
    std::vector<int> influence_vertex;      // which entry of `vertices` each influence belongs to
  };

  const BodyModel* model_;
  std::vector<ModelPoint> points_;
  std::vector<Resolved> resolved_;
  std::vector<std::vector<int>> pose_joints_;
  std::vector<bool> depends_on_expression_;
  const Jacobian* zeroed_jacobian_ = nullptr;  // the matrix last zeroed in full
  // Per-evaluation scratch.
  Eigen::Matrix3Xd rest_joints_;
  std::array<Eigen::Matrix3d, smplx::kJointCount> world_rotation_;
  std::array<Eigen::Matrix3d, smplx::kJointCount> rotation_derivative_;  // A_parent(j) J_l(w_j)
  Eigen::Matrix3Xd world_joints_;
  std::array<Eigen::Matrix<double, 3, 20>, smplx::kJointCount> joint_coefficient_jacobian_;  // d o_k / d [betas; expression]
};

}  // namespace tcap
