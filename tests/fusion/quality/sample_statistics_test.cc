// Order statistics and moments of plain samples: interpolated quantiles, population moments.
#include "fusion/quality/sample_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

TEST(SampleStatistics, QuantilesInterpolateAndMomentsArePopulation) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 2, 3}), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({0, 10}, 0.9), 9.0);
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_DOUBLE_EQ(StandardDeviation({1, 3}), 1.0);
  EXPECT_THROW(Quantile({1}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
