#pragma once
/// @file A one-line progress bar for long runs, drawn only when stderr is a terminal.

#include <chrono>
#include <string>

namespace tcap {

/// Prints "label [#####.....] 120/301  8.1 ms/frame" on stderr, redrawn in place at most
/// ten times a second; silent when stderr is not a terminal (logs and CI stay clean).
class ProgressBar {
 public:
  ProgressBar(std::string label, int total);
  ~ProgressBar();
  /// Reports that `done` of `total` items are finished.
  void Update(int done);
  /// Clears the bar's line.
  void Finish();

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace tcap
