#pragma once
/// @file The residual blocks of the total fit (Zhang et al., ICCV 2021, Eqs. 4 and 5):
/// model points against 3D keypoints or 2D detections, and the linear regularisers.

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include "common/geometry/camera.h"
#include "fusion/fitting/model_state.h"

namespace tcap {

/// sqrt(weight) * (point - target) for a 3D target (camera null) or
/// sqrt(weight) * (project(point) - target) for a 2D detection in `camera`.
/// Reads the point from `state`, which the solve evaluates before each residual pass.
class ModelPointCost : public ceres::CostFunction {
 public:
  ModelPointCost(const ModelState* state, int point, const Camera* camera, const Eigen::VectorXd& target,
                 double sqrt_weight);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const ModelState* state_;
  int point_;
  const Camera* camera_;
  Eigen::VectorXd target_;
  double sqrt_weight_;
};

/// sqrt(weight) * (x - target) on one parameter block.
class LinearPriorCost : public ceres::CostFunction {
 public:
  LinearPriorCost(const Eigen::VectorXd& target, double sqrt_weight);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::VectorXd target_;
  double sqrt_weight_;
};

/// sqrt(weight) * (distance of each axis-angle component outside [lower, upper]) on one
/// joint rotation: a soft anatomical limit.
class JointLimitCost : public ceres::SizedCostFunction<3, 3> {
 public:
  JointLimitCost(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double sqrt_weight);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::Vector3d lower_, upper_;
  double sqrt_weight_;
};

}  // namespace tcap
