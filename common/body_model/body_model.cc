#include "common/body_model/body_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/body_model/model_point_evaluator.h"
#include "common/geometry/rotation.h"

namespace tcap {
namespace {

void Require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument("body model: " + field + ": " + what);
}

std::string Shape(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + " x " + std::to_string(m.cols()); }

void RequireSize(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const std::string& field) {
  Require(m.rows() == rows && m.cols() == cols, field,
          "is " + Shape(m) + ", expected " + std::to_string(rows) + " x " + std::to_string(cols));
  Require(m.allFinite(), field, "has non-finite values");
}

void ValidatePoints(const std::vector<ModelPoint>& points, size_t expected, int vertex_count, const std::string& field) {
  Require(points.empty() || points.size() == expected, field,
          "has " + std::to_string(points.size()) + " points, expected " + std::to_string(expected) + " (or none)");
  for (size_t i = 0; i < points.size(); ++i) {
    const ModelPoint& p = points[i];
    const std::string where = field + "[" + std::to_string(i) + "]";
    if (p.joint >= 0) {
      Require(p.joint < smplx::kJointCount && p.vertices.empty(), where, "joint out of range or mixed with vertices");
      continue;
    }
    Require(!p.vertices.empty(), where, "names neither a joint nor vertices");
    for (const auto& [v, w] : p.vertices) {
      Require(v >= 0 && v < vertex_count, where, "vertex " + std::to_string(v) + " out of range");
      Require(std::isfinite(w), where, "non-finite vertex weight");
    }
  }
}

}  // namespace

BodyModel::BodyModel(BodyModelData data) : data_(std::move(data)) {
  const int V = vertex_count();
  Require(V > 0, "vertex_template", "no vertices");
  Require(data_.vertex_template.allFinite(), "vertex_template", "has non-finite values");
  RequireSize(data_.shape_dirs, 3 * V, smplx::kShapeCount, "shape_dirs");
  RequireSize(data_.expression_dirs, 3 * V, smplx::kExpressionCount, "expression_dirs");
  if (data_.pose_dirs.size() > 0) RequireSize(data_.pose_dirs, 3 * V, 9 * (smplx::kJointCount - 1), "pose_dirs");
  Require(static_cast<int>(data_.skin.size()) == V, "skin",
          "has " + std::to_string(data_.skin.size()) + " vertices, expected " + std::to_string(V));
  for (int v = 0; v < V; ++v) {
    double sum = 0.0;
    for (const SkinInfluence& s : data_.skin[v]) {
      Require(s.joint >= 0 && s.joint < smplx::kJointCount && std::isfinite(s.weight), "skin",
              "vertex " + std::to_string(v) + " has an invalid influence");
      sum += s.weight;
    }
    Require(std::abs(sum - 1.0) < 1e-3, "skin", "weights of vertex " + std::to_string(v) + " sum to " +
                                                    std::to_string(sum) + ", expected 1");
  }
  Require(data_.faces.size() == 0 || (data_.faces.minCoeff() >= 0 && data_.faces.maxCoeff() < V), "faces",
          "index a vertex out of range");
  RequireSize(data_.joint_template, 3, smplx::kJointCount, "joint_template");
  RequireSize(data_.joint_shape_dirs, 3 * smplx::kJointCount, smplx::kShapeCount, "joint_shape_dirs");
  RequireSize(data_.joint_expression_dirs, 3 * smplx::kJointCount, smplx::kExpressionCount, "joint_expression_dirs");
  Require(data_.left_hand_mean.allFinite() && data_.right_hand_mean.allFinite(), "hand means", "non-finite");
  ValidatePoints(data_.keypoints.body25, 25, V, "keypoints.body25");
  ValidatePoints(data_.keypoints.left_hand, 21, V, "keypoints.left_hand");
  ValidatePoints(data_.keypoints.right_hand, 21, V, "keypoints.right_hand");
  ValidatePoints(data_.keypoints.face68, 68, V, "keypoints.face68");
}

Eigen::Matrix3Xd BodyModel::RestJoints(const BodyModelParams& params) const {
  const Eigen::VectorXd offsets = data_.joint_shape_dirs * params.betas + data_.joint_expression_dirs * params.expression;
  return data_.joint_template + Eigen::Map<const Eigen::Matrix3Xd>(offsets.data(), 3, smplx::kJointCount);
}

PosedBody BodyModel::Pose(const BodyModelParams& params, bool with_mesh) const {
  const Eigen::Matrix3Xd rest = RestJoints(params);
  const auto& parents = smplx::Parents();
  PosedBody out;
  out.joints.resize(3, smplx::kJointCount);
  std::array<Eigen::Matrix3d, smplx::kJointCount> local;
  for (int j = 0; j < smplx::kJointCount; ++j) {
    local[j] = AxisAngleToMatrix(params.pose.col(j));
    const int p = parents[j];
    if (p < 0) {
      out.rotations[j] = local[j];
      out.joints.col(j) = rest.col(j) + params.transl;
    } else {
      out.rotations[j] = out.rotations[p] * local[j];
      out.joints.col(j) = out.joints.col(p) + out.rotations[p] * (rest.col(j) - rest.col(p));
    }
  }
  if (!with_mesh) return out;

  const int V = vertex_count();
  Eigen::VectorXd shaped = data_.shape_dirs * params.betas + data_.expression_dirs * params.expression;
  if (data_.pose_dirs.size() > 0) {
    Eigen::VectorXd feature(9 * (smplx::kJointCount - 1));
    for (int j = 1; j < smplx::kJointCount; ++j) {
      const Eigen::Matrix3d d = local[j] - Eigen::Matrix3d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) feature(9 * (j - 1) + 3 * r + c) = d(r, c);
      }
    }
    shaped += data_.pose_dirs * feature;
  }
  out.vertices.resize(3, V);
  for (int v = 0; v < V; ++v) {
    const Eigen::Vector3d rest_vertex = data_.vertex_template.col(v) + shaped.segment<3>(3 * v);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const SkinInfluence& s : data_.skin[v]) {
      sum += s.weight * (out.rotations[s.joint] * (rest_vertex - rest.col(s.joint)) + out.joints.col(s.joint));
    }
    out.vertices.col(v) = sum;
  }
  return out;
}

Eigen::Matrix3Xd BodyModel::Points(const BodyModelParams& params, const std::vector<ModelPoint>& points) const {
  ModelPointEvaluator evaluator(*this, points);
  Eigen::Matrix3Xd positions;
  const auto vector = params.ToVector();
  evaluator.Evaluate(vector.data(), &positions, nullptr);
  return positions;
}

}  // namespace tcap
