#include "edge/bootstrap/part_scores.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(PartScores, CrossModalityIsOneForAgreementAndFallsLinearly) {
  Eigen::Matrix3Xd detected(3, 2);
  detected << 10, 20, 10, 20, 1, 1;
  Eigen::Matrix2Xd regressed = detected.topRows<2>();
  EXPECT_DOUBLE_EQ(CrossModalityScore(regressed, detected, 100.0), 1.0);
  regressed(0, 0) += 25.0;  // half of diag / 2 away: that keypoint scores 0.5
  EXPECT_DOUBLE_EQ(CrossModalityScore(regressed, detected, 100.0), 0.75);
  regressed(0, 1) += 80.0;  // beyond diag / 2: clamped at 0
  EXPECT_DOUBLE_EQ(CrossModalityScore(regressed, detected, 100.0), 0.25);
}

TEST(PartScores, CrossModalityIgnoresUndetectedKeypoints) {
  Eigen::Matrix3Xd detected(3, 2);
  detected << 10, 20, 10, 20, 1, 0;
  Eigen::Matrix2Xd regressed = detected.topRows<2>();
  regressed(0, 1) += 1000.0;  // far away but not detected
  EXPECT_DOUBLE_EQ(CrossModalityScore(regressed, detected, 100.0), 1.0);
  detected(2, 0) = 0;
  EXPECT_DOUBLE_EQ(CrossModalityScore(regressed, detected, 100.0), 0.0);
  EXPECT_THROW(CrossModalityScore(regressed, detected, 0.0), std::invalid_argument);
  EXPECT_THROW(CrossModalityScore(Eigen::Matrix2Xd(2, 3), detected, 1.0), std::invalid_argument);
}

TEST(PartScores, CrossScaleScore) {
  EXPECT_DOUBLE_EQ(CrossScaleScore({0, 0}, {0, 0}, 50.0), 1.0);
  EXPECT_DOUBLE_EQ(CrossScaleScore({0, 0}, {3, 4}, 50.0), 0.8);
  EXPECT_DOUBLE_EQ(CrossScaleScore({0, 0}, {30, 40}, 50.0), 0.0);
}

}  // namespace
}  // namespace tcap
