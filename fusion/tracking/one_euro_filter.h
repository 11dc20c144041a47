#pragma once
/// @file The 1-euro filter: adaptive low-pass smoothing of a noisy signal.

#include <Eigen/Core>

namespace tcap {

/// Options of OneEuroFilter (Casiez, Roussel, Vogel, "1 euro filter", CHI 2012). The cutoff
/// frequency rises with speed, f_c = min_cutoff_hz + beta * |dx/dt|, so slow motion is
/// smoothed hard (little jitter) and fast motion barely (little lag).
struct OneEuroOptions {
  /// Cutoff at rest (Hz). Lower = smoother and laggier.
  double min_cutoff_hz = 1.5;
  /// Speed coefficient (s/m for positions in metres): how fast the cutoff opens with speed.
  double beta = 10.0;
  /// Cutoff of the derivative's own low-pass (Hz).
  double derivative_cutoff_hz = 1.0;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// A 1-euro filter on a 3D point sampled at a fixed rate.
class OneEuroFilter {
 public:
  OneEuroFilter() = default;
  /// Forgets the history: the next sample passes through unchanged.
  void Reset() { initialized_ = false; }
  /// Filters one sample taken `dt` seconds after the previous one and returns the estimate.
  Eigen::Vector3d Filter(const Eigen::Vector3d& x, double dt, const OneEuroOptions& options);
  /// Replaces the latest estimate by a better one of the same instant (its derivative is
  /// kept), so the next sample is smoothed against it. No effect before the first sample.
  void Correct(const Eigen::Vector3d& x) {
    if (initialized_) x_ = x;
  }

 private:
  bool initialized_ = false;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d dx_ = Eigen::Vector3d::Zero();
};

}  // namespace tcap
