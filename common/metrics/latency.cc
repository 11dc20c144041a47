#include "common/metrics/latency.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tcap {

LatencyWindow::LatencyWindow(size_t capacity) : ring_(capacity) {
  if (capacity == 0) throw std::invalid_argument("LatencyWindow: capacity must be > 0");
}

void LatencyWindow::Add(double ms) {
  if (!std::isfinite(ms) || ms < 0) {
    ++rejected_;
    return;
  }
  ring_[next_] = ms;
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
}

LatencySummary LatencyWindow::Summary() const {
  LatencySummary s;
  s.count = size_;
  if (size_ == 0) return s;
  std::vector<double> v(ring_.begin(), ring_.begin() + size_);
  std::sort(v.begin(), v.end());
  // Nearest rank: the smallest value with at least q of the samples at or below it.
  auto rank = [&](double q) { return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - 1)]; };
  s.p50 = rank(0.50);
  s.p90 = rank(0.90);
  s.p99 = rank(0.99);
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  return s;
}

void StageLatencies::Add(const std::string& stage, double ms) {
  auto it = windows_.find(stage);
  if (it == windows_.end()) it = windows_.emplace(stage, LatencyWindow(capacity_)).first;
  it->second.Add(ms);
}

std::map<std::string, LatencySummary> StageLatencies::Summaries() const {
  std::map<std::string, LatencySummary> out;
  for (const auto& [name, window] : windows_) out[name] = window.Summary();
  return out;
}

}  // namespace tcap
