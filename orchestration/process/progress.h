#pragma once
/// @file A one-line progress bar for long runs, drawn only when stderr is a terminal.

#include <chrono>
#include <string>

namespace tcap {

/// Prints "label [#####.....] 120/301  8.1 ms/frame  123.4 frames/s  ETA 1 s" on stderr,
/// redrawn in place at most ten times a second. When stderr is not a terminal (a log, CI)
/// the same figures go out as one plain line every `log_interval_s` (0: silent), so a
/// long run shows its progress there too.
class ProgressBar {
 public:
  ProgressBar(std::string label, int total, double log_interval_s = 0);
  ~ProgressBar();
  /// Reports that `done` of `total` items are finished.
  void Update(int done);
  /// Clears the bar's line.
  void Finish();

 private:
  std::string label_;
  int total_;
  bool terminal_;
  double log_interval_s_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace tcap
