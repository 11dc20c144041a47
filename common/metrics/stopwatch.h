#pragma once
/// @file Elapsed wall time in milliseconds on the steady clock: the one conversion every
/// stage timing, latency window and benchmark uses.

#include <chrono>

namespace tcap {

/// Milliseconds in a steady-clock duration (fractional).
inline double Milliseconds(std::chrono::steady_clock::duration elapsed) {
  return std::chrono::duration<double, std::milli>(elapsed).count();
}

/// Milliseconds from `start` to now.
inline double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return Milliseconds(std::chrono::steady_clock::now() - start);
}

}  // namespace tcap
