#include "fusion/tracking/bone_lengths.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcap {

namespace {

double Median(const std::deque<double>& values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

}  // namespace

BoneLengths::BoneLengths(int joint_count, int min_samples, int window, int relearn_after)
    : min_samples_(min_samples),
      window_(window),
      relearn_after_(relearn_after),
      samples_(joint_count),
      contradictions_(joint_count) {
  if (min_samples < 1 || window < min_samples || relearn_after < 1)
    throw std::invalid_argument("BoneLengths: need 1 <= min_samples <= window and relearn_after >= 1");
}

std::optional<double> BoneLengths::Expected(int joint) const {
  const auto& s = samples_[joint];
  if (static_cast<int>(s.size()) < min_samples_) return std::nullopt;
  return Median(s);
}

void BoneLengths::Record(int joint, double length) {
  auto& s = samples_[joint];
  s.push_back(length);
  if (static_cast<int>(s.size()) > window_) s.pop_front();
  contradictions_[joint].clear();
}

bool BoneLengths::Contradict(int joint, double length, double tolerance) {
  auto& c = contradictions_[joint];
  c.push_back(length);
  if (static_cast<int>(c.size()) > relearn_after_) c.pop_front();
  if (static_cast<int>(c.size()) < relearn_after_) return false;
  const double median = Median(c);
  for (double x : c)
    if (std::abs(x - median) > tolerance) return false;
  while (static_cast<int>(c.size()) > window_) c.pop_front();
  samples_[joint] = std::move(c);
  c.clear();
  return true;
}

}  // namespace tcap
