#include "fusion/association/ghost_check.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

constexpr int kViews = 4;

// Two people, A and B, seen by four views. A "ghost" took A's candidates in views 0 and 1
// and B's in views 2 and 3 (where rays of the two would cross), so A was triangulated from
// views 2 and 3 only and B from views 0 and 1.
struct Scene {
  std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  std::vector<Eigen::Matrix3Xd> people = {unit::Person(-0.6, 0.0), unit::Person(0.6, 0.2, 1.0)};
  unit::ProjectedFrame projected = unit::ProjectPeople(cameras, layout, people, unit::OwnerPaf(1.0, 0.0));
  CandidateGraph graph{cameras, layout, projected.frame};
  std::vector<ViewAssignment> assignment;  // [view][person][joint]
  std::vector<TriangulatedSkeleton> observed;

  Scene() {
    const int joints = layout.joint_count();
    assignment.assign(kViews, ViewAssignment(3, std::vector<int>(joints, -1)));
    for (int v = 0; v < kViews; ++v) {
      const int owner_of_ghost_view = v < 2 ? 0 : 1;
      assignment[v][owner_of_ghost_view == 0 ? 1 : 0] = projected.index[v][owner_of_ghost_view == 0 ? 1 : 0];
      assignment[v][2] = projected.index[v][owner_of_ghost_view];
    }
    for (int k = 0; k < 2; ++k) observed.push_back(Triangulate(k));
    // The ghost: where its rays "meet" does not matter, only whose candidates they are.
    TriangulatedSkeleton ghost = EmptyTriangulatedSkeleton(kViews, joints);
    ghost.position = 0.5 * (people[0] + people[1]);
    ghost.position.row(2).array() += 0.3;
    ghost.valid.assign(joints, true);
    ghost.valid_count = joints;
    ghost.quality.setOnes(joints);
    for (int v = 0; v < kViews; ++v) ghost.inlier[v].assign(joints, true);
    observed.push_back(ghost);
  }

  TriangulatedSkeleton Triangulate(int person) const {
    std::vector<std::vector<int>> choice(kViews);
    for (int v = 0; v < kViews; ++v) choice[v] = assignment[v][person];
    return TriangulateSkeleton(cameras, graph, choice, {});
  }

  std::vector<bool> Ghosts(const std::vector<bool>& considered, const AssociationOptions& o = {}) const {
    return FindGhosts(graph, assignment, observed, considered, o);
  }
};

TEST(UnitGhostCheck, APersonMadeOfOtherPeoplesDetectionsIsAGhost) {
  const Scene scene;
  ASSERT_EQ(scene.observed[0].valid_count, 25);
  ASSERT_EQ(scene.observed[1].valid_count, 25);
  EXPECT_EQ(scene.Ghosts({true, true, true}), (std::vector<bool>{false, false, true}));
}

TEST(UnitGhostCheck, OnlyPeopleTriangulatedThisFrameExplainCandidates) {
  const Scene scene;
  // Without B, half of the ghost's candidates are nobody else's: it may be somebody.
  EXPECT_EQ(scene.Ghosts({true, false, true}), (std::vector<bool>{false, false, false}));
  AssociationOptions o;
  o.ghost_fraction = 0.5;
  EXPECT_EQ(scene.Ghosts({true, false, true}, o), (std::vector<bool>{false, false, true}));
}

TEST(UnitGhostCheck, ASecondTrackOfOnePersonIsNoGhost) {
  Scene scene;
  // Track 2 follows B from the views B's own track did not take (views 2 and 3): it
  // coincides with B (FollowOnePerson), to be merged into B, not dropped.
  for (int v = 0; v < kViews; ++v)
    scene.assignment[v][2] = v < 2 ? std::vector<int>(25, -1) : scene.projected.index[v][1];
  scene.observed[2] = scene.Triangulate(2);
  ASSERT_EQ(scene.observed[2].valid_count, 25);
  EXPECT_EQ(scene.Ghosts({true, true, true}), (std::vector<bool>{false, false, false}));
}

TEST(UnitGhostCheck, FewExplainedCandidatesAreNoGhost) {
  Scene scene;
  // The ghost keeps only three joints' candidates: fewer than min_tracked_joints.
  for (int v = 0; v < kViews; ++v)
    for (int j = 3; j < 25; ++j) scene.observed[2].inlier[v][j] = false;
  AssociationOptions o;
  o.min_tracked_joints = 13;  // 3 joints x 4 views = 12 candidates
  EXPECT_EQ(scene.Ghosts({true, true, true}, o), (std::vector<bool>{false, false, false}));
  o.min_tracked_joints = 12;
  EXPECT_EQ(scene.Ghosts({true, true, true}, o), (std::vector<bool>{false, false, true}));
}

}  // namespace
}  // namespace tcap
