// The one milliseconds conversion of stage timings: fractional, and measured from a point
// in the past on the steady clock.
#include "common/metrics/stopwatch.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(Stopwatch, DurationsAreFractionalMilliseconds) {
  EXPECT_DOUBLE_EQ(Milliseconds(std::chrono::microseconds(1500)), 1.5);
  EXPECT_DOUBLE_EQ(Milliseconds(std::chrono::seconds(2)), 2000.0);
  EXPECT_DOUBLE_EQ(Milliseconds(std::chrono::steady_clock::duration::zero()), 0.0);
}

TEST(Stopwatch, TimeSinceAPointInThePastIsAtLeastHowFarBackItIs) {
  const auto start = std::chrono::steady_clock::now() - std::chrono::milliseconds(40);
  EXPECT_GE(MillisecondsSince(start), 40.0);
}

}  // namespace
}  // namespace tcap
