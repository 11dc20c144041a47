#include "synthetic/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

FloorPath::FloorPath(std::vector<PathWaypoint> waypoints, double period, double smoothing_s)
    : waypoints_(std::move(waypoints)), period_(period), smoothing_(smoothing_s) {
  if (waypoints_.empty()) throw std::invalid_argument("FloorPath: no waypoints");
  if (!(period_ > 0)) throw std::invalid_argument("FloorPath: period must be positive");
  if (!(smoothing_ >= 0)) throw std::invalid_argument("FloorPath: smoothing must be non-negative");
  for (size_t i = 0; i < waypoints_.size(); ++i) {
    const double t = waypoints_[i].time;
    if (!(t >= 0 && t < period_)) throw std::invalid_argument("FloorPath: waypoint times must lie in [0, period)");
    if (i > 0 && !(t > waypoints_[i - 1].time))
      throw std::invalid_argument("FloorPath: waypoint times must be strictly increasing");
  }
}

Eigen::Vector2d FloorPath::Linear(double t) const {
  const double tau = t - period_ * std::floor(t / period_);  // [0, period)
  const auto& w = waypoints_;
  // The segment containing tau, with the wrap-around segment last -> first + period.
  auto later = std::upper_bound(w.begin(), w.end(), tau, [](double v, const PathWaypoint& p) { return v < p.time; });
  PathWaypoint a, b;
  if (later == w.begin() || later == w.end()) {
    a = w.back();
    b = w.front();
    if (later == w.begin()) a.time -= period_;
    else b.time += period_;
  } else {
    a = *(later - 1);
    b = *later;
  }
  const double span = b.time - a.time;
  const double s = span > 0 ? (tau - a.time) / span : 0.0;
  return (1.0 - s) * a.position + s * b.position;
}

Eigen::Vector2d FloorPath::Integral(double a, double b) const {
  // Breakpoints inside (a, b): every waypoint time, repeated with the period.
  std::vector<double> knots = {a, b};
  for (const PathWaypoint& w : waypoints_) {
    for (double k = std::ceil((a - w.time) / period_); w.time + k * period_ < b; ++k) {
      const double t = w.time + k * period_;
      if (t > a) knots.push_back(t);
    }
  }
  std::sort(knots.begin(), knots.end());
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t i = 1; i < knots.size(); ++i)
    sum += 0.5 * (knots[i] - knots[i - 1]) * (Linear(knots[i - 1]) + Linear(knots[i]));
  return sum;
}

Eigen::Vector2d FloorPath::Position(double t) const {
  if (smoothing_ <= 0) return Linear(t);
  return Integral(t - smoothing_, t + smoothing_) / (2.0 * smoothing_);
}

Eigen::Vector2d FloorPath::Velocity(double t) const {
  constexpr double h = 0.01;
  return (Position(t + h) - Position(t - h)) / (2.0 * h);
}

std::vector<BodyState> IntegrateWalk(const FloorPath& path, const WalkStyle& style, int frame_count, double fps,
                                     const FloorPath* face) {
  constexpr double kMovingSpeed = 0.15;  // m/s: below this the person counts as standing
  std::vector<BodyState> states(std::max(0, frame_count));
  const double stride = style.stride_per_stature * style.stature;
  const double max_turn = style.turn_rate / fps;
  double heading = 0.0, walked = 0.0;
  Eigen::Vector2d previous = path.Position(0.0);
  for (int f = 0; f < frame_count; ++f) {
    const double t = f / fps;
    const Eigen::Vector2d p = path.Position(t);
    const Eigen::Vector2d v = path.Velocity(t);
    const double speed = v.norm();
    double target = heading;
    if (speed > kMovingSpeed) {
      target = std::atan2(v.y(), v.x());
    } else if (face != nullptr) {
      const Eigen::Vector2d to = face->Position(t) - p;
      if (to.norm() > 0.05) target = std::atan2(to.y(), to.x());
    }
    if (f == 0) {
      heading = target;
      if (speed <= kMovingSpeed && face == nullptr) {
        // Standing at the start with nobody to face: look where the path goes next.
        const Eigen::Vector2d ahead = path.Position(1.0) - p;
        if (ahead.norm() > 1e-3) heading = std::atan2(ahead.y(), ahead.x());
      }
    } else {
      heading = WrapAngle(heading + std::clamp(WrapAngle(target - heading), -max_turn, max_turn));
      walked += (p - previous).norm();
    }
    previous = p;
    BodyState& s = states[f];
    s.position = p;
    s.heading = heading;
    s.gait_phase = style.initial_gait_phase + 2.0 * kPi * walked / stride;
    s.gait_amplitude = std::clamp(speed / style.nominal_speed, 0.0, 1.1);
    s.head_yaw = 0.15 * std::sin(0.9 * t + style.head_phase);
  }
  return states;
}

}  // namespace tcap
