#pragma once
/// @file Floor trajectories for synthetic people: timed waypoints, smoothed into a path,
/// and integrated into per-frame body states (heading, gait phase and amplitude).

#include <Eigen/Core>
#include <vector>

#include "synthetic/body.h"

namespace tcap {

/// A floor position (m) to be reached at `time` (s).
struct PathWaypoint {
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

/// A periodic floor path. Between consecutive waypoints the person moves at constant
/// speed (two equal positions = standing); after the last waypoint the path returns to
/// the first one, reached again at `first.time + period`. The piecewise-linear path is
/// averaged over a sliding window of +-`smoothing_s`, which rounds corners and eases
/// starts and stops: people turn and accelerate smoothly instead of instantly.
class FloorPath {
 public:
  /// @throws std::invalid_argument for no waypoints, times not strictly increasing,
  /// times outside [0, period), or a non-positive period or negative smoothing.
  FloorPath(std::vector<PathWaypoint> waypoints, double period, double smoothing_s = 0.3);

  /// The smoothed position at time t (any real t; the path repeats with the period).
  Eigen::Vector2d Position(double t) const;
  /// The unsmoothed piecewise-linear position at time t.
  Eigen::Vector2d Linear(double t) const;
  /// Smoothed velocity (m/s), by central difference.
  Eigen::Vector2d Velocity(double t) const;
  double period() const { return period_; }

 private:
  // Integral of Linear() over [a, b], exact: Linear() is linear between breakpoints.
  Eigen::Vector2d Integral(double a, double b) const;

  std::vector<PathWaypoint> waypoints_;
  double period_;
  double smoothing_;
};

/// How a person moves along a path.
struct WalkStyle {
  double stature = 1.75;      ///< m; sets the stride length
  double stride_per_stature = 0.8;  ///< stride (two steps) = 0.8 H: about 1.4 m at 1.75 m
  double nominal_speed = 1.3;  ///< speed (m/s) at which the gait amplitude is 1 (capped at 1.1)
  double turn_rate = 3.5;      ///< maximum heading change (rad/s): a turn on the spot takes about 1 s
  double initial_gait_phase = 0.0;  ///< rad
  double head_phase = 0.0;     ///< phase of the slow look-around head yaw (rad)
};

/// Per-frame body states of a person walking `path`, frames at t = f / fps. The heading
/// turns, at most `turn_rate`, towards the walking direction while moving faster than
/// 0.15 m/s, and otherwise towards `face` (a second path, e.g. a conversation partner)
/// when given. The gait phase advances with the distance walked, so feet do not skate
/// and standing people stop stepping; the gait amplitude follows the speed.
std::vector<BodyState> IntegrateWalk(const FloorPath& path, const WalkStyle& style, int frame_count, double fps,
                                     const FloorPath* face = nullptr);

}  // namespace tcap
