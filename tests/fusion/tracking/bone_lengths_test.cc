#include "fusion/tracking/bone_lengths.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap {
namespace {

TEST(UnitBoneLengths, UnknownUntilMinSamplesThenTheMedian) {
  BoneLengths bones(/*joint_count=*/4, /*min_samples=*/3, /*window=*/10, /*relearn_after=*/10);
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
  BoneLengths bones(1, 1, 10, /*relearn_after=*/10);
  for (double x : {0.4, 0.1, 0.3, 0.2}) bones.Record(0, x);
  ASSERT_TRUE(bones.Expected(0).has_value());
  EXPECT_GE(*bones.Expected(0), 0.2);
  EXPECT_LE(*bones.Expected(0), 0.3);
}

TEST(UnitBoneLengths, JointsAreIndependent) {
  BoneLengths bones(3, 1, 5, /*relearn_after=*/10);
  bones.Record(1, 0.25);
  EXPECT_FALSE(bones.Expected(0).has_value());
  EXPECT_DOUBLE_EQ(*bones.Expected(1), 0.25);
  EXPECT_FALSE(bones.Expected(2).has_value());
}

TEST(UnitBoneLengths, TheWindowDropsTheOldestSamples) {
  BoneLengths bones(1, /*min_samples=*/2, /*window=*/3, /*relearn_after=*/10);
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

TEST(UnitBoneLengths, AgreeingContradictionsInARowReplaceTheLearntLength) {
  BoneLengths bones(1, /*min_samples=*/3, /*window=*/10, /*relearn_after=*/4);
  for (int i = 0; i < 5; ++i) bones.Record(0, 0.33);  // learnt from a wrong parse
  EXPECT_FALSE(bones.Contradict(0, 0.52, 0.1));
  EXPECT_FALSE(bones.Contradict(0, 0.55, 0.1));
  EXPECT_FALSE(bones.Contradict(0, 0.50, 0.1));
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.33);  // three are not yet enough
  EXPECT_TRUE(bones.Contradict(0, 0.53, 0.1));
  ASSERT_TRUE(bones.Expected(0).has_value());
  EXPECT_GE(*bones.Expected(0), 0.52);  // the median of the four
  EXPECT_LE(*bones.Expected(0), 0.53);
}

TEST(UnitBoneLengths, ContradictionsThatDisagreeOrAreInterruptedRelearnNothing) {
  BoneLengths bones(1, 1, 10, /*relearn_after=*/3);
  bones.Record(0, 0.30);
  // Scattered: a wrist given to whoever is near, not a different forearm.
  for (double x : {0.50, 0.80, 0.55, 0.90, 0.52, 0.85}) EXPECT_FALSE(bones.Contradict(0, x, 0.1));
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.30);
  // An accepted measurement between them restarts the count.
  EXPECT_FALSE(bones.Contradict(0, 0.50, 0.1));
  EXPECT_FALSE(bones.Contradict(0, 0.50, 0.1));
  bones.Record(0, 0.30);
  EXPECT_FALSE(bones.Contradict(0, 0.50, 0.1));
  EXPECT_FALSE(bones.Contradict(0, 0.50, 0.1));
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.30);
  EXPECT_TRUE(bones.Contradict(0, 0.50, 0.1));
  EXPECT_DOUBLE_EQ(*bones.Expected(0), 0.50);
}

TEST(UnitBoneLengths, InvalidSizesAreRejected) {
  EXPECT_THROW(BoneLengths(1, 0, 10, 3), std::invalid_argument);
  EXPECT_THROW(BoneLengths(1, 5, 4, 3), std::invalid_argument);
  EXPECT_THROW(BoneLengths(1, 1, 10, 0), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
