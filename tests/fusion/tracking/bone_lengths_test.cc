#include "fusion/tracking/bone_lengths.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(UnitBoneLengths, UnknownUntilMinSamplesThenTheMedian) {
  BoneLengths bones(/*joint_count=*/4, /*min_samples=*/3, /*window=*/10);
  EXPECT_FALSE(bones.Expected(2).has_value());
  bones.Record(2, 0.30);
  bones.Record(2, 0.10);
  EXPECT_FALSE(bones.Expected(2).has_value());
  bones.Record(2, 0.50);
  ASSERT_TRUE(bones.Expected(2).has_value());
  EXPECT_DOUBLE_EQ(*bones.Expected(2), 0.30);
  // An outlier does not move the median far: {0.1, 0.3, 0.5, 0.31, 9.0} -> 0.31.
  bones.Record(2, 0.31);
  bones.Record(2, 9.0);
  EXPECT_DOUBLE_EQ(*bones.Expected(2), 0.31);
}

TEST(UnitBoneLengths, EvenCountGivesAMiddleValue) {
  BoneLengths bones(1, 1, 10);
  for (double x : {0.4, 0.1, 0.3, 0.2}) bones.Record(0, x);
  ASSERT_TRUE(bones.Expected(0).has_value());
  EXPECT_GE(*bones.Expected(0), 0.2);
  EXPECT_LE(*bones.Expected(0), 0.3);
}

TEST(UnitBoneLengths, JointsAreIndependent) {
  BoneLengths bones(3, 1, 5);
  bones.Record(1, 0.25);
  EXPECT_FALSE(bones.Expected(0).has_value());
  EXPECT_DOUBLE_EQ(*bones.Expected(1), 0.25);
  EXPECT_FALSE(bones.Expected(2).has_value());
}

TEST(UnitBoneLengths, TheWindowDropsTheOldestSamples) {
  BoneLengths bones(1, /*min_samples=*/2, /*window=*/3);
  for (int i = 0; i < 3; ++i) bones.Record(0, 1.0);
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 1.0);
  bones.Record(0, 0.2);  // window {1.0, 1.0, 0.2}
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 1.0);
  bones.Record(0, 0.2);  // window {1.0, 0.2, 0.2}: the first 1.0 is gone
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.2);
  bones.Record(0, 0.2);  // window {0.2, 0.2, 0.2}
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.2);
  // Still known: the window keeps at least min_samples.
  for (int i = 0; i < 10; ++i) bones.Record(0, 0.5);
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.5);
}

}  // namespace
}  // namespace tcap
