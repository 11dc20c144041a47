#include "common/body_model/model_point_evaluator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/geometry/rotation.h"

namespace tcap {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

constexpr int kCoefficientCount = smplx::kShapeCount + smplx::kExpressionCount;

using Coefficients = Eigen::Matrix<double, kCoefficientCount, 1>;
using CoefficientJacobian = Eigen::Matrix<double, 3, kCoefficientCount>;

/// The evaluator's per-evaluation scratch, by reference: the kinematic chain at the
/// parameters (rest and posed joints, world rotations) and, for the Jacobian, each joint's
/// A_parent(j) J_l(w_j) and d o_k / d [betas; expression].
struct Chain {
  Eigen::Matrix3Xd& rest_joints;
  std::array<Eigen::Matrix3d, smplx::kJointCount>& world_rotation;
  std::array<Eigen::Matrix3d, smplx::kJointCount>& rotation_derivative;
  Eigen::Matrix3Xd& world_joints;
  std::array<CoefficientJacobian, smplx::kJointCount>& joint_coefficient_jacobian;
};

/// The shape and expression coefficients of `params`, stacked [betas; expression].
Coefficients StackedCoefficients(const double* params) {
  Coefficients coefficients;
  coefficients.head<smplx::kShapeCount>() =
      Eigen::Map<const Eigen::Matrix<double, smplx::kShapeCount, 1>>(params + smplx::kBetasOffset);
  coefficients.tail<smplx::kExpressionCount>() =
      Eigen::Map<const Eigen::Matrix<double, smplx::kExpressionCount, 1>>(params + smplx::kExpressionOffset);
  return coefficients;
}

/// The shaped rest joints: template plus shape and expression offsets.
void SetRestJoints(const BodyModelData& d, const Coefficients& coefficients, const Chain& c) {
  const Eigen::VectorXd joint_offsets = d.joint_shape_dirs * coefficients.head<smplx::kShapeCount>() +
                                        d.joint_expression_dirs * coefficients.tail<smplx::kExpressionCount>();
  c.rest_joints = d.joint_template + Eigen::Map<const Eigen::Matrix3Xd>(joint_offsets.data(), 3, smplx::kJointCount);
}

/// Poses joint j from its parent (posed before it): world rotation and position, and with
/// `want_jacobian` its rotation derivative and coefficient Jacobian.
void PoseJoint(const BodyModelData& d, const double* params, int j, bool want_jacobian, const Chain& c) {
  const Eigen::Map<const Eigen::Vector3d> transl(params + smplx::kTranslOffset);
  const Eigen::Vector3d w = Eigen::Map<const Eigen::Vector3d>(params + smplx::kPoseOffset + 3 * j);
  const Eigen::Matrix3d local = AxisAngleToMatrix(w);
  const int p = smplx::Parents()[j];
  const Eigen::Matrix3d parent_rotation = p < 0 ? Eigen::Matrix3d::Identity() : c.world_rotation[p];
  c.world_rotation[j] = parent_rotation * local;
  if (p < 0) {
    c.world_joints.col(j) = c.rest_joints.col(j) + transl;
  } else {
    c.world_joints.col(j) = c.world_joints.col(p) + parent_rotation * (c.rest_joints.col(j) - c.rest_joints.col(p));
  }
  if (!want_jacobian) return;
  c.rotation_derivative[j] = parent_rotation * So3LeftJacobian(w);
  CoefficientJacobian rest_jacobian;
  rest_jacobian << d.joint_shape_dirs.middleRows<3>(3 * j), d.joint_expression_dirs.middleRows<3>(3 * j);
  if (p < 0) {
    c.joint_coefficient_jacobian[j] = rest_jacobian;
  } else {
    CoefficientJacobian parent_rest;
    parent_rest << d.joint_shape_dirs.middleRows<3>(3 * p), d.joint_expression_dirs.middleRows<3>(3 * p);
    c.joint_coefficient_jacobian[j] = c.joint_coefficient_jacobian[p] + parent_rotation * (rest_jacobian - parent_rest);
  }
}

/// One point's sums over its influences: its position, total weight and d position / d
/// coefficients, and per joint of its chain what its rotation columns need.
struct PointSums {
  Eigen::Vector3d position;
  double total_weight;
  CoefficientJacobian coefficient_jacobian;
  std::array<Eigen::Vector3d, smplx::kJointCount> moment_sum;  // sum of w_k p_k over influences below joint j
  std::array<double, smplx::kJointCount> weight_sum;

  /// Zero, for a point moved by `pose_joints` (the only entries of the per-joint sums it reads).
  void Reset(const std::vector<int>& pose_joints) {
    position = Eigen::Vector3d::Zero();
    coefficient_jacobian = CoefficientJacobian::Zero();
    total_weight = 0.0;
    for (int j : pose_joints) {
      moment_sum[j].setZero();
      weight_sum[j] = 0.0;
    }
  }
};

/// A point at joint k: the posed joint, with weight 1.
void AddJointPoint(int k, const Chain& c, PointSums* s) {
  s->position = c.world_joints.col(k);
  s->total_weight = 1.0;
  s->coefficient_jacobian = c.joint_coefficient_jacobian[k];
  for (int j = k; j >= 0; j = smplx::Parents()[j]) {
    s->moment_sum[j] += s->position;
    s->weight_sum[j] += 1.0;
  }
}

/// Vertex v's skinning influence `influence` (its weight times the vertex's) on a vertex point:
/// the shaped vertex moved by the influence's joint.
void AddVertexInfluence(const BodyModelData& d, const Coefficients& coefficients, int v, const SkinInfluence& influence,
                        bool want_jacobian, const Chain& c, PointSums* s) {
  const int k = influence.joint;
  const double weight = influence.weight;
  const Eigen::Vector3d rest_vertex =
      d.vertex_template.col(v) + d.shape_dirs.middleRows<3>(3 * v) * coefficients.head<smplx::kShapeCount>() +
      d.expression_dirs.middleRows<3>(3 * v) * coefficients.tail<smplx::kExpressionCount>();
  const Eigen::Vector3d posed = c.world_rotation[k] * (rest_vertex - c.rest_joints.col(k)) + c.world_joints.col(k);
  s->position += weight * posed;
  s->total_weight += weight;
  if (!want_jacobian) return;
  CoefficientJacobian vertex_jacobian;
  vertex_jacobian << d.shape_dirs.middleRows<3>(3 * v), d.expression_dirs.middleRows<3>(3 * v);
  CoefficientJacobian rest_joint_jacobian;
  rest_joint_jacobian << d.joint_shape_dirs.middleRows<3>(3 * k), d.joint_expression_dirs.middleRows<3>(3 * k);
  s->coefficient_jacobian +=
      weight * (c.world_rotation[k] * (vertex_jacobian - rest_joint_jacobian) + c.joint_coefficient_jacobian[k]);
  for (int j = k; j >= 0; j = smplx::Parents()[j]) {
    s->moment_sum[j] += weight * posed;
    s->weight_sum[j] += weight;
  }
}

/// Point i's Jacobian rows (3 i .. 3 i + 2): translation, the rotations of `pose_joints`,
/// shape and expression.
void WriteJacobianRows(const PointSums& s, const std::vector<int>& pose_joints, const Chain& c, int i,
                       ModelPointEvaluator::Jacobian* jacobian) {
  auto rows = jacobian->middleRows<3>(3 * i);
  rows.middleCols<3>(smplx::kTranslOffset) = s.total_weight * Eigen::Matrix3d::Identity();
  for (int j : pose_joints) {
    rows.middleCols<3>(smplx::kPoseOffset + 3 * j) =
        -Skew(s.moment_sum[j] - s.weight_sum[j] * c.world_joints.col(j)) * c.rotation_derivative[j];
  }
  rows.middleCols<smplx::kShapeCount>(smplx::kBetasOffset) = s.coefficient_jacobian.leftCols<smplx::kShapeCount>();
  rows.middleCols<smplx::kExpressionCount>(smplx::kExpressionOffset) =
      s.coefficient_jacobian.rightCols<smplx::kExpressionCount>();
}

}  // namespace

ModelPointEvaluator::ModelPointEvaluator(const BodyModel& model, std::vector<ModelPoint> points)
    : model_(&model), points_(std::move(points)) {
  const BodyModelData& d = model.data();
  const auto& parents = smplx::Parents();
  resolved_.resize(points_.size());
  pose_joints_.resize(points_.size());
  depends_on_expression_.assign(points_.size(), false);
  for (size_t i = 0; i < points_.size(); ++i) {
    const ModelPoint& p = points_[i];
    Resolved& r = resolved_[i];
    std::vector<int> joints;
    if (p.joint >= 0) {
      if (p.joint >= smplx::kJointCount) throw std::invalid_argument("model point " + std::to_string(i) + ": joint out of range");
      joints.push_back(p.joint);
      depends_on_expression_[i] = !d.joint_expression_dirs.middleRows(3 * p.joint, 3).isZero();
    } else {
      if (p.vertices.empty()) throw std::invalid_argument("model point " + std::to_string(i) + ": no joint and no vertices");
      for (const auto& [v, weight] : p.vertices) {
        if (v < 0 || v >= model.vertex_count()) {
          throw std::invalid_argument("model point " + std::to_string(i) + ": vertex " + std::to_string(v) +
                                      " out of range (model has " + std::to_string(model.vertex_count()) + ")");
        }
        const int slot = static_cast<int>(r.vertices.size());
        r.vertices.push_back(v);
        r.vertex_weights.push_back(weight);
        if (!d.expression_dirs.middleRows(3 * v, 3).isZero()) depends_on_expression_[i] = true;
        for (const SkinInfluence& s : d.skin[v]) {
          r.influences.push_back({s.joint, s.weight * weight});
          r.influence_vertex.push_back(slot);
          joints.push_back(s.joint);
          if (!d.joint_expression_dirs.middleRows(3 * s.joint, 3).isZero()) depends_on_expression_[i] = true;
        }
      }
    }
    std::vector<bool> used(smplx::kJointCount, false);
    for (int k : joints) {
      for (int j = k; j >= 0; j = parents[j]) used[j] = true;
    }
    for (int j = 0; j < smplx::kJointCount; ++j) {
      if (used[j]) pose_joints_[i].push_back(j);
    }
  }
  rest_joints_.resize(3, smplx::kJointCount);
  world_joints_.resize(3, smplx::kJointCount);
}

void ModelPointEvaluator::Evaluate(const double* params, Eigen::Matrix3Xd* positions, Jacobian* jacobian) {
  const BodyModelData& d = model_->data();
  const Coefficients coefficients = StackedCoefficients(params);
  const Chain chain{rest_joints_, world_rotation_, rotation_derivative_, world_joints_, joint_coefficient_jacobian_};
  SetRestJoints(d, coefficients, chain);
  const bool want_jacobian = jacobian != nullptr;
  for (int j = 0; j < smplx::kJointCount; ++j) PoseJoint(d, params, j, want_jacobian, chain);

  const int n = point_count();
  positions->resize(3, n);
  // Each point writes the same columns on every call (its chain is fixed), so the others
  // need zeroing only when this matrix is new to the evaluator: a 3N x 188 memset per call
  // was a tenth of a fit's time.
  if (want_jacobian && (jacobian != zeroed_jacobian_ || jacobian->rows() != 3 * n)) {
    jacobian->setZero(3 * n, smplx::kParamCount);
    zeroed_jacobian_ = jacobian;
  }
  PointSums sums;
  for (int i = 0; i < n; ++i) {
    const Resolved& r = resolved_[i];
    sums.Reset(pose_joints_[i]);
    if (points_[i].joint >= 0) {
      AddJointPoint(points_[i].joint, chain, &sums);
    } else {
      for (size_t s = 0; s < r.influences.size(); ++s) {
        AddVertexInfluence(d, coefficients, r.vertices[r.influence_vertex[s]], r.influences[s], want_jacobian, chain,
                           &sums);
      }
    }
    positions->col(i) = sums.position;
    if (want_jacobian) WriteJacobianRows(sums, pose_joints_[i], chain, i, jacobian);
  }
}

}  // namespace tcap
