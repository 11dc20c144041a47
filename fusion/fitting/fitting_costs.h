#pragma once
/// @file The residual blocks of the total fit (Zhang et al., ICCV 2021, Eqs. 4 and 5):
/// model points against 3D keypoints or 2D detections, and the per-segment regularisers.

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"
#include "fusion/fitting/model_state.h"

namespace tcap {

/// Model points against their observations, as one residual block: 3D targets (camera
/// null; residual sqrt(w_i) (p_i - t_i)) or 2D detections in `camera` (residual
/// sqrt(w_i) rho(project(p_i) - t_i)). rho is the identity within `huber_pixels` of the
/// target and scales the error e to sqrt(huber / |e|) e beyond it, so a point's squared
/// residual grows like huber |e| instead of |e|^2 (Huber's robust loss, per point, with its
/// exact derivative); huber_pixels = 0 turns it off.
/// All points must move with the same segments (ModelState::SegmentsOf), which are the
/// block's parameter blocks in that order: grouping such points (the keypoints of one
/// finger, the landmarks of one face) gives Ceres fewer, taller blocks, which its sparse
/// normal equations form much faster than many two-row ones. Reads the points from
/// `state`, which the solve evaluates before each residual pass.
class ModelPointCost : public ceres::CostFunction {
 public:
  /// `targets` has 3 (3D) or 2 (2D) rows and one column per point.
  /// @throws std::invalid_argument when the points move with different segments.
  ModelPointCost(const ModelState* state, std::vector<int> points, const Camera* camera, Eigen::MatrixXd targets,
                 std::vector<double> sqrt_weights, double huber_pixels);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const ModelState* state_;
  std::vector<int> points_;
  const Camera* camera_;
  Eigen::MatrixXd targets_;
  std::vector<double> sqrt_weights_;
  double huber_;
};

/// sqrt_weights[i] * (x[i] - target[i]) over one parameter block.
class LinearPriorCost : public ceres::CostFunction {
 public:
  LinearPriorCost(const Eigen::VectorXd& target, const Eigen::VectorXd& sqrt_weights);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::VectorXd target_, sqrt_weights_;
};

/// sqrt(weight) * (distance of x[i] outside [lower[i], upper[i]]) over one parameter
/// block: soft anatomical limits (infinite bounds for unlimited entries).
class JointLimitCost : public ceres::CostFunction {
 public:
  JointLimitCost(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double sqrt_weight);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::VectorXd lower_, upper_;
  double sqrt_weight_;
};

}  // namespace tcap
