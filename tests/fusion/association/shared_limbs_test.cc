#include "fusion/association/shared_limbs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

constexpr int kRWrist = 4, kRElbow = 3;

/// `X` triangulated with the joints `joints` valid (all when empty).
TriangulatedSkeleton Observed(const Eigen::Matrix3Xd& X, const std::vector<int>& joints = {}) {
  TriangulatedSkeleton s = EmptyTriangulatedSkeleton(2, static_cast<int>(X.cols()));
  for (int j = 0; j < X.cols(); ++j) {
    if (!joints.empty() && std::find(joints.begin(), joints.end(), j) == joints.end()) continue;
    s.position.col(j) = X.col(j);
    s.valid[j] = true;
    ++s.valid_count;
  }
  return s;
}

const std::vector<int>& Parents() { return Body25Layout().parents; }

// Person A, whole. A birth in a hug cut person C in two: track B holds C's upper body and
// hips and A's right leg, track D C's hips and legs. B lets go of A's leg, which joins it to
// D (their hips coincide); A keeps the leg.
TEST(UnitSharedLimbs, APartHoldingThePartnersLegLetsGoWhereThatJoinsItToTheRest) {
  const Eigen::Matrix3Xd a = unit::Person(0.0, 0.0), c = unit::Person(0.5, 0.1, 0.5);
  const std::vector<int> leg = {10, 11, 22, 23, 24};  // right knee, ankle, toes, heel
  Eigen::Matrix3Xd b = c;
  for (int j : leg) b.col(j) = a.col(j);
  std::vector<int> b_valid = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 15, 16, 17, 18};
  b_valid.insert(b_valid.end(), leg.begin(), leg.end());
  const std::vector<TriangulatedSkeleton> observed = {
      Observed(a), Observed(b, b_valid), Observed(c, {8, 9, 10, 11, 12, 13, 14, 19, 20, 21, 22, 23, 24})};
  ASSERT_FALSE(FollowOnePerson(observed[1], observed[2], 0.08));
  const auto release = FindDoublyHeldJoints(observed, {true, true, true}, Parents(), 0.08);
  for (int j = 0; j < 25; ++j) {
    EXPECT_FALSE(release[0][j]) << j;
    EXPECT_EQ(release[1][j], std::find(leg.begin(), leg.end(), j) != leg.end()) << j;
    EXPECT_FALSE(release[2][j]) << j;
  }
  // Without D, letting go joins B to nobody: B keeps tracking the leg.
  const auto alone = FindDoublyHeldJoints(observed, {true, true, false}, Parents(), 0.08);
  for (const auto& person : alone)
    for (int j = 0; j < 25; ++j) EXPECT_FALSE(person[j]) << j;
}

// A handshake: the two people's right wrists meet, their elbows do not. A lone joint at
// one place is no shared limb, even where a third track could take the rest.
TEST(UnitSharedLimbs, TwoPeoplesWristsThatMeetAreNoSharedLimb) {
  const Eigen::Matrix3Xd a = unit::Person(0.0, 0.0);
  Eigen::Matrix3Xd b = unit::Person(0.8, 0.0, 3.14159);
  b.col(kRWrist) = a.col(kRWrist) + Eigen::Vector3d(0.03, 0.0, 0.0);
  const auto release =
      FindDoublyHeldJoints({Observed(a), Observed(b), Observed(b, {kRWrist, kRElbow})}, {true, true, true}, Parents(), 0.08);
  for (const auto& person : release)
    for (int j = 0; j < 25; ++j) EXPECT_FALSE(person[j]) << j;
}

// Two tracks of one person (FollowOnePerson) are merged, not pruned.
TEST(UnitSharedLimbs, TwoTracksOfOnePersonAreLeftToTheMerge) {
  const Eigen::Matrix3Xd a = unit::Person(0.0, 0.0);
  const auto release = FindDoublyHeldJoints({Observed(a), Observed(a, {0, 1, 2, 3, 4})}, {true, true}, Parents(), 0.08);
  for (const auto& person : release)
    for (int j = 0; j < 25; ++j) EXPECT_FALSE(person[j]) << j;
}

}  // namespace
}  // namespace tcap
