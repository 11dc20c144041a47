#include "calibration/check/shift_onset.h"

#include <gtest/gtest.h>

#include <vector>

namespace tcap {
namespace {

TEST(UnitShiftOnset, FindsTheFrameAStepBeginsAtDespiteNoisyFrames) {
  std::vector<FrameShift> shifts;
  for (int f = 100; f < 200; ++f) {
    // Frames 100-136 near (1, 0), frames 137- near (1, 20); every 7th frame is an outlier.
    const double wobble = (f % 7 == 0) ? 15.0 : 0.3 * ((f * 37) % 5 - 2);
    shifts.push_back({f, Eigen::Vector2d(1.0 + wobble, (f >= 137 ? 20.0 : 0.0) + wobble)});
  }
  EXPECT_EQ(ShiftOnset(shifts, Eigen::Vector2d(0, 20), -1), 137);
}

TEST(UnitShiftOnset, TooFewFramesGiveTheFallback) {
  EXPECT_EQ(ShiftOnset({}, Eigen::Vector2d(1, 0), 42), 42);
  EXPECT_EQ(ShiftOnset({{5, Eigen::Vector2d(3, 0)}}, Eigen::Vector2d(1, 0), 42), 42);
}

}  // namespace
}  // namespace tcap
