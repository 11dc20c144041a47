#include "fusion/tracking/bone_lengths.h"

#include <algorithm>

namespace tcap {

BoneLengths::BoneLengths(int joint_count, int min_samples, int window)
    : min_samples_(min_samples), window_(window), samples_(joint_count) {}

std::optional<double> BoneLengths::Expected(int joint) const {
  const auto& s = samples_[joint];
  if (static_cast<int>(s.size()) < min_samples_) return std::nullopt;
  std::vector<double> sorted(s.begin(), s.end());
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

void BoneLengths::Record(int joint, double length) {
  auto& s = samples_[joint];
  s.push_back(length);
  if (static_cast<int>(s.size()) > window_) s.pop_front();
}

}  // namespace tcap
