#include "common/body_model/model_point_evaluator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

constexpr int kCoefficientCount = smplx::kShapeCount + smplx::kExpressionCount;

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
  const auto& parents = smplx::Parents();
  Eigen::Matrix<double, kCoefficientCount, 1> coefficients;
  coefficients.head<smplx::kShapeCount>() =
      Eigen::Map<const Eigen::Matrix<double, smplx::kShapeCount, 1>>(params + smplx::kBetasOffset);
  coefficients.tail<smplx::kExpressionCount>() =
      Eigen::Map<const Eigen::Matrix<double, smplx::kExpressionCount, 1>>(params + smplx::kExpressionOffset);
  const Eigen::Map<const Eigen::Vector3d> transl(params + smplx::kTranslOffset);

  const Eigen::VectorXd joint_offsets = d.joint_shape_dirs * coefficients.head<smplx::kShapeCount>() +
                                        d.joint_expression_dirs * coefficients.tail<smplx::kExpressionCount>();
  rest_joints_ = d.joint_template + Eigen::Map<const Eigen::Matrix3Xd>(joint_offsets.data(), 3, smplx::kJointCount);

  const bool want_jacobian = jacobian != nullptr;
  for (int j = 0; j < smplx::kJointCount; ++j) {
    const Eigen::Vector3d w = Eigen::Map<const Eigen::Vector3d>(params + smplx::kPoseOffset + 3 * j);
    const Eigen::Matrix3d local = AxisAngleToMatrix(w);
    const int p = parents[j];
    const Eigen::Matrix3d parent_rotation = p < 0 ? Eigen::Matrix3d::Identity() : world_rotation_[p];
    world_rotation_[j] = parent_rotation * local;
    if (p < 0) {
      world_joints_.col(j) = rest_joints_.col(j) + transl;
    } else {
      world_joints_.col(j) = world_joints_.col(p) + parent_rotation * (rest_joints_.col(j) - rest_joints_.col(p));
    }
    if (!want_jacobian) continue;
    rotation_derivative_[j] = parent_rotation * So3LeftJacobian(w);
    Eigen::Matrix<double, 3, kCoefficientCount> rest_jacobian;
    rest_jacobian << d.joint_shape_dirs.middleRows<3>(3 * j), d.joint_expression_dirs.middleRows<3>(3 * j);
    if (p < 0) {
      joint_coefficient_jacobian_[j] = rest_jacobian;
    } else {
      Eigen::Matrix<double, 3, kCoefficientCount> parent_rest;
      parent_rest << d.joint_shape_dirs.middleRows<3>(3 * p), d.joint_expression_dirs.middleRows<3>(3 * p);
      joint_coefficient_jacobian_[j] = joint_coefficient_jacobian_[p] + parent_rotation * (rest_jacobian - parent_rest);
    }
  }

  const int n = point_count();
  positions->resize(3, n);
  // Each point writes the same columns on every call (its chain is fixed), so the others
  // need zeroing only when this matrix is new to the evaluator: a 3N x 188 memset per call
  // was a tenth of a fit's time.
  if (want_jacobian && (jacobian != zeroed_jacobian_ || jacobian->rows() != 3 * n)) {
    jacobian->setZero(3 * n, smplx::kParamCount);
    zeroed_jacobian_ = jacobian;
  }
  std::array<Eigen::Vector3d, smplx::kJointCount> moment_sum;  // sum of w_k p_k over influences below joint j
  std::array<double, smplx::kJointCount> weight_sum;
  for (int i = 0; i < n; ++i) {
    const ModelPoint& point = points_[i];
    const Resolved& r = resolved_[i];
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, kCoefficientCount> coefficient_jacobian = Eigen::Matrix<double, 3, kCoefficientCount>::Zero();
    double total_weight = 0.0;
    for (int j : pose_joints_[i]) {
      moment_sum[j].setZero();
      weight_sum[j] = 0.0;
    }
    if (point.joint >= 0) {
      const int k = point.joint;
      position = world_joints_.col(k);
      total_weight = 1.0;
      coefficient_jacobian = joint_coefficient_jacobian_[k];
      for (int j = k; j >= 0; j = parents[j]) {
        moment_sum[j] += position;
        weight_sum[j] += 1.0;
      }
    } else {
      for (size_t s = 0; s < r.influences.size(); ++s) {
        const int v = r.vertices[r.influence_vertex[s]];
        const int k = r.influences[s].joint;
        const double weight = r.influences[s].weight;
        const Eigen::Vector3d rest_vertex = d.vertex_template.col(v) +
                                            d.shape_dirs.middleRows<3>(3 * v) * coefficients.head<smplx::kShapeCount>() +
                                            d.expression_dirs.middleRows<3>(3 * v) * coefficients.tail<smplx::kExpressionCount>();
        const Eigen::Vector3d posed = world_rotation_[k] * (rest_vertex - rest_joints_.col(k)) + world_joints_.col(k);
        position += weight * posed;
        total_weight += weight;
        if (!want_jacobian) continue;
        Eigen::Matrix<double, 3, kCoefficientCount> vertex_jacobian;
        vertex_jacobian << d.shape_dirs.middleRows<3>(3 * v), d.expression_dirs.middleRows<3>(3 * v);
        Eigen::Matrix<double, 3, kCoefficientCount> rest_joint_jacobian;
        rest_joint_jacobian << d.joint_shape_dirs.middleRows<3>(3 * k), d.joint_expression_dirs.middleRows<3>(3 * k);
        coefficient_jacobian +=
            weight * (world_rotation_[k] * (vertex_jacobian - rest_joint_jacobian) + joint_coefficient_jacobian_[k]);
        for (int j = k; j >= 0; j = parents[j]) {
          moment_sum[j] += weight * posed;
          weight_sum[j] += weight;
        }
      }
    }
    positions->col(i) = position;
    if (!want_jacobian) continue;
    auto rows = jacobian->middleRows<3>(3 * i);
    rows.middleCols<3>(smplx::kTranslOffset) = total_weight * Eigen::Matrix3d::Identity();
    for (int j : pose_joints_[i]) {
      rows.middleCols<3>(smplx::kPoseOffset + 3 * j) =
          -Skew(moment_sum[j] - weight_sum[j] * world_joints_.col(j)) * rotation_derivative_[j];
    }
    rows.middleCols<smplx::kShapeCount>(smplx::kBetasOffset) = coefficient_jacobian.leftCols<smplx::kShapeCount>();
    rows.middleCols<smplx::kExpressionCount>(smplx::kExpressionOffset) =
        coefficient_jacobian.rightCols<smplx::kExpressionCount>();
  }
}

}  // namespace tcap
