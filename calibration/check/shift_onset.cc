#include "calibration/check/shift_onset.h"

#include <cmath>
#include <limits>

#include "fusion/quality/sample_statistics.h"

namespace tcap {
namespace {

/// Summed |v - median(v)| over [begin, end).
double Deviation(const std::vector<double>& values, size_t begin, size_t end) {
  const std::vector<double> part(values.begin() + static_cast<std::ptrdiff_t>(begin),
                                 values.begin() + static_cast<std::ptrdiff_t>(end));
  const double median = Median(part);
  double sum = 0.0;
  for (double v : part) sum += std::abs(v - median);
  return sum;
}

}  // namespace

std::int64_t ShiftOnset(const std::vector<FrameShift>& shifts, const Eigen::Vector2d& direction,
                        std::int64_t fallback) {
  if (shifts.size() < 2) return fallback;
  const Eigen::Vector2d u = direction.norm() > 0 ? direction.normalized() : Eigen::Vector2d::UnitX();
  std::vector<double> along;
  for (const FrameShift& s : shifts) along.push_back(s.shift.dot(u));
  double best = std::numeric_limits<double>::infinity();
  std::int64_t onset = fallback;
  for (size_t split = 1; split < along.size(); ++split) {
    const double cost = Deviation(along, 0, split) + Deviation(along, split, along.size());
    if (cost < best) {
      best = cost;
      onset = shifts[split].frame;
    }
  }
  return onset;
}

}  // namespace tcap
