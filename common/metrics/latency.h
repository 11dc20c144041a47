#pragma once
/// @file Latency statistics for node health: per-stage percentiles over a sliding window.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace tcap {

/// Percentiles of a set of durations (milliseconds).
struct LatencySummary {
  size_t count = 0;
  double p50 = 0, p90 = 0, p99 = 0, max = 0, mean = 0;
};

/// The last `capacity` durations of one stage. Percentiles are nearest-rank over the
/// window, so a stall shows in p99/max for as long as it stays in the window.
class LatencyWindow {
 public:
  /// @throws std::invalid_argument when capacity is 0.
  explicit LatencyWindow(size_t capacity = 1000);
  /// Records one duration (ms); non-finite or negative values are ignored and counted.
  void Add(double ms);
  LatencySummary Summary() const;
  size_t rejected() const { return rejected_; }

 private:
  std::vector<double> ring_;
  size_t next_ = 0;
  size_t size_ = 0;
  size_t rejected_ = 0;
};

/// Latency windows by stage name ("assembly", "association", "publish", ...), in name order.
class StageLatencies {
 public:
  explicit StageLatencies(size_t capacity = 1000) : capacity_(capacity) {}
  void Add(const std::string& stage, double ms);
  std::map<std::string, LatencySummary> Summaries() const;

 private:
  size_t capacity_;
  std::map<std::string, LatencyWindow> windows_;
};

}  // namespace tcap
