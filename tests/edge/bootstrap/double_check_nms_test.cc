#include "edge/bootstrap/double_check_nms.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

using P = PartProposal;
constexpr BodyPart L = BodyPart::kLeftHand, R = BodyPart::kRightHand, F = BodyPart::kFace;

TEST(DoubleCheckNms, AHandCaughtByTwoPeopleGoesToTheBetterScore) {
  // Person 0's and person 1's right-hand RoIs both found the same hand (a handshake).
  const std::vector<P> proposals = {{0, R, {100, 100, 40, 40}, 1.1}, {1, R, {102, 101, 40, 40}, 1.7}};
  EXPECT_EQ(DoubleCheckNms(proposals, 0.5), std::vector<int>({1}));
}

TEST(DoubleCheckNms, OnePersonsPartKeepsOneProposalAndDistantBoxesSurvive) {
  const std::vector<P> proposals = {
      {0, L, {0, 0, 30, 30}, 1.2},     // person 0, left: the better of two boxes
      {0, L, {200, 0, 30, 30}, 0.9},   // person 0, left again: a duplicate detection elsewhere
      {0, R, {400, 0, 30, 30}, 0.5},   // person 0, right: no overlap with anything
      {1, L, {20, 0, 30, 30}, 1.0},    // person 1, left, overlaps person 0's left by IoU 0.2: kept
  };
  EXPECT_EQ(DoubleCheckNms(proposals, 0.5), std::vector<int>({0, 3, 2}));
}

TEST(DoubleCheckNms, TiesGoToTheLowerPersonIdThenLeftBeforeRight) {
  const std::vector<P> tie_people = {{3, R, {0, 0, 10, 10}, 1.0}, {2, R, {0, 0, 10, 10}, 1.0}};
  EXPECT_EQ(DoubleCheckNms(tie_people, 0.5), std::vector<int>({1}));
  // One person's left and right RoIs caught the same box (hands together): same score,
  // the left proposal wins the tie, the right one is suppressed.
  const std::vector<P> tie_sides = {{5, R, {0, 0, 10, 10}, 1.0}, {5, L, {0, 0, 10, 10}, 1.0}};
  EXPECT_EQ(DoubleCheckNms(tie_sides, 0.5), std::vector<int>({1}));
}

TEST(DoubleCheckNms, ThresholdIsInclusiveAndFacesDoNotSuppressHands) {
  // IoU exactly 0.5: 20x10 boxes offset by a third of their width overlap 2/3 / (4/3) = 0.5.
  const std::vector<P> half = {{0, L, {0, 0, 30, 10}, 2.0}, {1, L, {10, 0, 30, 10}, 1.0}};
  EXPECT_EQ(DoubleCheckNms(half, 0.5), std::vector<int>({0}));
  EXPECT_EQ(DoubleCheckNms(half, 0.51), std::vector<int>({0, 1}));
  const std::vector<P> face_and_hand = {{0, F, {0, 0, 50, 50}, 2.0}, {1, R, {5, 5, 45, 45}, 1.0}};
  EXPECT_EQ(DoubleCheckNms(face_and_hand, 0.5), std::vector<int>({0, 1}));
  EXPECT_TRUE(DoubleCheckNms({}, 0.5).empty());
}

}  // namespace
}  // namespace tcap
