#include "fusion/tracking/one_euro_filter.h"

#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

/// Smoothing factor of an exponential low-pass with cutoff f at sample period dt.
double Alpha(double cutoff_hz, double dt) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff_hz);
  return 1.0 / (1.0 + tau / dt);
}

}  // namespace

void OneEuroOptions::Validate() const {
  if (!(min_cutoff_hz > 0)) throw std::invalid_argument("OneEuroOptions: min_cutoff_hz must be > 0");
  if (!(beta >= 0)) throw std::invalid_argument("OneEuroOptions: beta must be >= 0");
  if (!(derivative_cutoff_hz > 0)) throw std::invalid_argument("OneEuroOptions: derivative_cutoff_hz must be > 0");
}

Eigen::Vector3d OneEuroFilter::Filter(const Eigen::Vector3d& x, double dt, const OneEuroOptions& options) {
  if (!initialized_ || !(dt > 0)) {
    initialized_ = true;
    x_ = x;
    dx_.setZero();
    return x_;
  }
  const Eigen::Vector3d raw_dx = (x - x_) / dt;
  dx_ += Alpha(options.derivative_cutoff_hz, dt) * (raw_dx - dx_);
  const double cutoff = options.min_cutoff_hz + options.beta * dx_.norm();
  x_ += Alpha(cutoff, dt) * (x - x_);
  return x_;
}

}  // namespace tcap
