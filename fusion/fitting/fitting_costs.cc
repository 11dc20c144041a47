#include "fusion/fitting/fitting_costs.h"


namespace tcap {

ModelPointCost::ModelPointCost(const ModelState* state, int point, const Camera* camera, const Eigen::VectorXd& target,
                               double sqrt_weight)
    : state_(state), point_(point), camera_(camera), target_(target), sqrt_weight_(sqrt_weight) {
  set_num_residuals(camera ? 2 : 3);
  for (const ParameterBlockSpan& b : state->BlocksOf(point)) mutable_parameter_block_sizes()->push_back(b.size);
}

bool ModelPointCost::Evaluate(double const* const*, double* residuals, double** jacobians) const {
  const Eigen::Vector3d p = state_->positions().col(point_);
  const int n = num_residuals();
  Eigen::Matrix<double, Eigen::Dynamic, 3> d_residual_d_point(n, 3);
  if (camera_) {
    Eigen::Vector2d pixel;
    Eigen::Matrix<double, 2, 3> projection_jacobian;
    if (!camera_->Project(p, &pixel, &projection_jacobian)) return false;  // behind the camera: reject the step
    Eigen::Map<Eigen::Vector2d> r(residuals);
    r = sqrt_weight_ * (pixel - Eigen::Vector2d(target_));
    d_residual_d_point = sqrt_weight_ * projection_jacobian;
  } else {
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = sqrt_weight_ * (p - Eigen::Vector3d(target_));
    d_residual_d_point = sqrt_weight_ * Eigen::Matrix3d::Identity();
  }
  if (!jacobians) return true;
  const auto& blocks = state_->BlocksOf(point_);
  const auto rows = state_->jacobian().middleRows<3>(3 * point_);
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (!jacobians[b]) continue;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> out(jacobians[b], n,
                                                                                          blocks[b].size);
    out.noalias() = d_residual_d_point * rows.middleCols(blocks[b].offset, blocks[b].size);
  }
  return true;
}

LinearPriorCost::LinearPriorCost(const Eigen::VectorXd& target, double sqrt_weight)
    : target_(target), sqrt_weight_(sqrt_weight) {
  set_num_residuals(static_cast<int>(target.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(target.size()));
}

bool LinearPriorCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int n = num_residuals();
  Eigen::Map<Eigen::VectorXd> r(residuals, n);
  r = sqrt_weight_ * (Eigen::Map<const Eigen::VectorXd>(parameters[0], n) - target_);
  if (jacobians && jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], n, n) =
        sqrt_weight_ * Eigen::MatrixXd::Identity(n, n);
  }
  return true;
}

JointLimitCost::JointLimitCost(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double sqrt_weight)
    : lower_(lower), upper_(upper), sqrt_weight_(sqrt_weight) {}

bool JointLimitCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  for (int a = 0; a < 3; ++a) {
    const double x = parameters[0][a];
    const bool outside = x < lower_(a) || x > upper_(a);
    residuals[a] = x < lower_(a) ? sqrt_weight_ * (x - lower_(a)) : x > upper_(a) ? sqrt_weight_ * (x - upper_(a)) : 0.0;
    if (jacobians && jacobians[0]) {
      for (int b = 0; b < 3; ++b) jacobians[0][3 * a + b] = (a == b && outside) ? sqrt_weight_ : 0.0;
    }
  }
  return true;
}

}  // namespace tcap
