#include "fusion/fitting/fitting_costs.h"

#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

ModelPointCost::ModelPointCost(const ModelState* state, std::vector<int> points, const Camera* camera,
                               Eigen::MatrixXd targets, std::vector<double> sqrt_weights, double huber_pixels)
    : state_(state),
      points_(std::move(points)),
      camera_(camera),
      targets_(std::move(targets)),
      sqrt_weights_(std::move(sqrt_weights)),
      huber_(huber_pixels) {
  if (points_.empty() || targets_.cols() != static_cast<Eigen::Index>(points_.size()) ||
      sqrt_weights_.size() != points_.size()) {
    throw std::invalid_argument("ModelPointCost: needs one target and one weight per point, and a point");
  }
  for (int p : points_) {
    if (state->SegmentsOf(p) != state->SegmentsOf(points_[0])) {
      throw std::invalid_argument("ModelPointCost: points move with different segments");
    }
  }
  set_num_residuals(static_cast<int>(points_.size()) * (camera ? 2 : 3));
  for (int s : state->SegmentsOf(points_[0])) {
    mutable_parameter_block_sizes()->push_back(static_cast<int>(ModelState::Segments()[s].entries.size()));
  }
}

bool ModelPointCost::Evaluate(double const* const*, double* residuals, double** jacobians) const {
  const int dim = camera_ ? 2 : 3;
  const int n = num_residuals();
  const std::vector<int>& segments = state_->SegmentsOf(points_[0]);
  for (size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3d p = state_->positions().col(points_[i]);
    Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 3, 3> d_residual_d_point(dim, 3);
    Eigen::Map<Eigen::VectorXd> r(residuals + dim * i, dim);
    if (camera_) {
      Eigen::Vector2d pixel;
      Eigen::Matrix<double, 2, 3> projection_jacobian;
      if (!camera_->Project(p, &pixel, &projection_jacobian)) return false;  // behind the camera: reject the step
      const Eigen::Vector2d e = pixel - targets_.col(i).head<2>();
      const double norm = e.norm();
      Eigen::Matrix2d robust = Eigen::Matrix2d::Identity();
      double scale = 1.0;
      if (huber_ > 0 && norm > huber_) {
        scale = std::sqrt(huber_ / norm);
        robust = scale * (Eigen::Matrix2d::Identity() - 0.5 * e * e.transpose() / (norm * norm));
      }
      r = sqrt_weights_[i] * scale * e;
      d_residual_d_point = sqrt_weights_[i] * robust * projection_jacobian;
    } else {
      r = sqrt_weights_[i] * (p - targets_.col(i).head<3>());
      d_residual_d_point = sqrt_weights_[i] * Eigen::Matrix3d::Identity();
    }
    if (!jacobians) continue;
    const auto rows = state_->jacobian().middleRows<3>(3 * points_[i]);
    for (size_t b = 0; b < segments.size(); ++b) {
      if (!jacobians[b]) continue;
      const std::vector<int>& entries = ModelState::Segments()[segments[b]].entries;
      Eigen::Map<RowMajorMatrix> out(jacobians[b], n, static_cast<Eigen::Index>(entries.size()));
      for (size_t k = 0; k < entries.size(); ++k) out.block(dim * i, k, dim, 1).noalias() = d_residual_d_point * rows.col(entries[k]);
    }
  }
  return true;
}

LinearPriorCost::LinearPriorCost(const Eigen::VectorXd& target, const Eigen::VectorXd& sqrt_weights)
    : target_(target), sqrt_weights_(sqrt_weights) {
  set_num_residuals(static_cast<int>(target.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(target.size()));
}

bool LinearPriorCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int n = num_residuals();
  Eigen::Map<Eigen::VectorXd> r(residuals, n);
  r = sqrt_weights_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(parameters[0], n) - target_);
  if (jacobians && jacobians[0]) {
    Eigen::Map<RowMajorMatrix> j(jacobians[0], n, n);
    j = sqrt_weights_.asDiagonal();
  }
  return true;
}

JointLimitCost::JointLimitCost(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, double sqrt_weight)
    : lower_(lower), upper_(upper), sqrt_weight_(sqrt_weight) {
  set_num_residuals(static_cast<int>(lower.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(lower.size()));
}

bool JointLimitCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int n = num_residuals();
  if (jacobians && jacobians[0]) Eigen::Map<RowMajorMatrix>(jacobians[0], n, n).setZero();
  for (int a = 0; a < n; ++a) {
    const double x = parameters[0][a];
    const bool below = x < lower_(a), above = x > upper_(a);
    residuals[a] = below ? sqrt_weight_ * (x - lower_(a)) : above ? sqrt_weight_ * (x - upper_(a)) : 0.0;
    if (jacobians && jacobians[0] && (below || above)) jacobians[0][a * n + a] = sqrt_weight_;
  }
  return true;
}

}  // namespace tcap
