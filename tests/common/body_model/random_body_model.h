#pragma once
// A random SMPL-X-layout model for tests of the generic model code: vertices scattered
// around the rest joints, two to three skinning influences each, random shape,
// expression and (optionally) pose directions.

#include <random>

#include "common/body_model/body_model.h"

namespace tcap::testing {

inline BodyModelData RandomBodyModelData(int vertex_count, unsigned seed, bool with_pose_dirs) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> joint(0, smplx::kJointCount - 1);
  BodyModelData d;
  d.name = "random";
  const auto& parents = smplx::Parents();
  d.joint_template.resize(3, smplx::kJointCount);
  for (int j = 0; j < smplx::kJointCount; ++j) {
    const Eigen::Vector3d offset(0.1 * normal(rng), 0.1 * normal(rng), 0.1 * normal(rng));
    d.joint_template.col(j) = parents[j] < 0 ? Eigen::Vector3d(0, 0.9, 0) : Eigen::Vector3d(d.joint_template.col(parents[j]) + offset);
  }
  d.joint_shape_dirs = 0.01 * Eigen::MatrixXd::NullaryExpr(3 * smplx::kJointCount, smplx::kShapeCount, [&] { return normal(rng); });
  d.joint_expression_dirs = Eigen::MatrixXd::Zero(3 * smplx::kJointCount, smplx::kExpressionCount);
  d.joint_expression_dirs.middleRows(3 * smplx::kJaw, 3) =
      0.005 * Eigen::MatrixXd::NullaryExpr(3, smplx::kExpressionCount, [&] { return normal(rng); });
  d.vertex_template.resize(3, vertex_count);
  d.skin.resize(vertex_count);
  for (int v = 0; v < vertex_count; ++v) {
    const int a = joint(rng), b = joint(rng);
    const double w = std::uniform_real_distribution<double>(0.2, 0.8)(rng);
    d.skin[v] = {{a, w}, {b, 1.0 - w}};
    d.vertex_template.col(v) = d.joint_template.col(a) + Eigen::Vector3d(0.05 * normal(rng), 0.05 * normal(rng), 0.05 * normal(rng));
  }
  d.shape_dirs = 0.01 * Eigen::MatrixXd::NullaryExpr(3 * vertex_count, smplx::kShapeCount, [&] { return normal(rng); });
  d.expression_dirs = 0.01 * Eigen::MatrixXd::NullaryExpr(3 * vertex_count, smplx::kExpressionCount, [&] { return normal(rng); });
  if (with_pose_dirs) {
    d.pose_dirs = 0.001 * Eigen::MatrixXd::NullaryExpr(3 * vertex_count, 9 * (smplx::kJointCount - 1), [&] { return normal(rng); });
  }
  d.faces.resize(3, vertex_count - 2);
  for (int f = 0; f + 2 < vertex_count; ++f) d.faces.col(f) << f, f + 1, f + 2;
  return d;
}

inline BodyModelParams RandomParams(std::mt19937& rng, double pose_sigma) {
  std::normal_distribution<double> normal(0.0, 1.0);
  BodyModelParams p;
  p.pose = pose_sigma * Eigen::Matrix<double, 3, smplx::kJointCount>::NullaryExpr([&] { return normal(rng); });
  p.transl = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  p.betas = Eigen::Matrix<double, smplx::kShapeCount, 1>::NullaryExpr([&] { return normal(rng); });
  p.expression = Eigen::Matrix<double, smplx::kExpressionCount, 1>::NullaryExpr([&] { return normal(rng); });
  return p;
}

}  // namespace tcap::testing
