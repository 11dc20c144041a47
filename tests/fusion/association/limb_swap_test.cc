#include "fusion/association/limb_swap.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

constexpr int kRAnkle = 11;
const std::vector<int> kRightFoot = {kRAnkle, 22, 23, 24};  // the ankle and the joints below it

/// Two people seen by four cameras, and each view's assignment of their candidates.
struct Crossed {
  std::vector<Camera> cameras = unit::Rig(4);
  const SkeletonLayout& layout = Body25Layout();
  LimbGraph limbs{layout};
  std::vector<int> order = KinematicOrder(layout);
  unit::ProjectedFrame projected;

  explicit Crossed(double same_paf, double cross_paf) {
    projected = unit::ProjectPeople(cameras, layout, {unit::Person(0.0, -0.3, 0.3), unit::Person(0.2, 0.3, -2.8)},
                                    unit::OwnerPaf(same_paf, cross_paf));
  }
  /// Every joint with its owner, except in `crossed_views`, where each follows the other's
  /// right foot from the ankle down.
  std::vector<ViewAssignment> Assignment(const std::vector<int>& crossed_views) const {
    std::vector<ViewAssignment> a = projected.index;
    for (int v : crossed_views)
      for (int j : kRightFoot) std::swap(a[v][0][j], a[v][1][j]);
    return a;
  }
  int Swap(std::vector<ViewAssignment>* assignment) const {
    const CandidateGraph graph(cameras, layout, projected.frame);
    return SwapCrossedLimbs(graph, limbs, layout.parents, order, AssociationOptions(), assignment);
  }
};

TEST(LimbSwap, PeopleWhoFollowEachOthersFootGetTheirOwnBackOnTheWordOfThePafs) {
  const Crossed scene(0.9, 0.4);
  std::vector<ViewAssignment> assignment = scene.Assignment({0, 1, 2, 3});
  EXPECT_EQ(scene.Swap(&assignment), 1);
  EXPECT_EQ(assignment, scene.projected.index);
}

TEST(LimbSwap, RightlyFollowedLimbsAndPafsThatCannotTellThePeopleApartChangeNothing) {
  const Crossed right(0.9, 0.4);
  std::vector<ViewAssignment> assignment = right.Assignment({});
  EXPECT_EQ(right.Swap(&assignment), 0);
  EXPECT_EQ(assignment, right.projected.index);

  const Crossed blind(0.7, 0.7);
  assignment = blind.Assignment({0, 1, 2, 3});
  EXPECT_EQ(blind.Swap(&assignment), 0);
  EXPECT_EQ(assignment, blind.Assignment({0, 1, 2, 3}));
}

TEST(LimbSwap, OneViewForOrOneViewAgainstIsNoEvidence) {
  const Crossed scene(0.9, 0.4);
  // The second person's ankle is undetected in three views (a limb carried over while hidden
  // does not vote): one view is left, fewer than min_swap_views.
  std::vector<ViewAssignment> assignment = scene.Assignment({0, 1, 2, 3});
  for (int v = 1; v < 4; ++v) assignment[v][1][kRAnkle] = -1;
  const std::vector<ViewAssignment> before = assignment;
  EXPECT_EQ(scene.Swap(&assignment), 0);
  EXPECT_EQ(assignment, before);
  // Three views cross the feet, one has them right: the views disagree, nothing moves.
  assignment = scene.Assignment({1, 2, 3});
  EXPECT_EQ(scene.Swap(&assignment), 0);
  EXPECT_EQ(assignment, scene.Assignment({1, 2, 3}));
}

}  // namespace
}  // namespace tcap
