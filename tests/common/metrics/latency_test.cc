#include "common/metrics/latency.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tcap {
namespace {

TEST(MetricsLatency, NearestRankPercentilesOfOneToHundred) {
  LatencyWindow w(1000);
  for (int i = 100; i >= 1; --i) w.Add(i);  // order must not matter
  const LatencySummary s = w.Summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 50);
  EXPECT_DOUBLE_EQ(s.p90, 90);
  EXPECT_DOUBLE_EQ(s.p99, 99);
  EXPECT_DOUBLE_EQ(s.max, 100);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
}

TEST(MetricsLatency, WindowForgetsOldSamples) {
  LatencyWindow w(10);
  w.Add(1000);  // a stall, then 10 fast samples push it out
  for (int i = 0; i < 10; ++i) w.Add(1);
  EXPECT_EQ(w.Summary().count, 10u);
  EXPECT_DOUBLE_EQ(w.Summary().max, 1);
}

TEST(MetricsLatency, RejectsNonsenseAndEmptyIsZero) {
  LatencyWindow w(4);
  EXPECT_EQ(w.Summary().count, 0u);
  w.Add(-1);
  w.Add(std::nan(""));
  w.Add(INFINITY);
  EXPECT_EQ(w.rejected(), 3u);
  EXPECT_EQ(w.Summary().count, 0u);
  EXPECT_THROW(LatencyWindow(0), std::invalid_argument);
}

TEST(MetricsLatency, StagesAreKeptApart) {
  StageLatencies stages(100);
  stages.Add("association", 1);
  stages.Add("association", 3);
  stages.Add("publish", 10);
  const auto s = stages.Summaries();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.at("association").max, 3);
  EXPECT_EQ(s.at("publish").count, 1u);
}

}  // namespace
}  // namespace tcap
