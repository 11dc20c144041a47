#include "fusion/association/joint_completion.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

constexpr int kViews = 4;
constexpr int kRAnkle = 11, kRBigToe = 22, kRSmallToe = 23;

// Two people 1.2 m apart, seen by four views, every joint detected. Person 0 is tracked
// without a prediction of its right big toe. Views 2 and 3 missed its right ankle and small
// toe, so no PAF reached their big-toe candidates; the ankle's PAF placed the big toe in
// view 0 and none in view 1. Person 1 claimed its own candidates everywhere.
struct Scene {
  std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  std::vector<Eigen::Matrix3Xd> people = {unit::Person(-0.6, 0.0), unit::Person(0.6, 0.2, 1.0)};
  unit::ProjectedFrame projected = unit::ProjectPeople(cameras, layout, people, unit::OwnerPaf(1.0, 0.0));
  CandidateGraph graph{cameras, layout, projected.frame};
  std::vector<std::vector<std::vector<int>>> choices;  // [person][view][joint]
  PersonPrediction prediction;
  std::vector<bool> established = std::vector<bool>(25, true);  // every learnt bone

  Scene() {
    choices.assign(2, std::vector<std::vector<int>>(kViews));
    for (int k = 0; k < 2; ++k)
      for (int v = 0; v < kViews; ++v) choices[k][v] = projected.index[v][k];
    for (int v = 1; v < kViews; ++v) choices[0][v][kRBigToe] = choices[0][v][kRSmallToe] = -1;
    for (int v = 2; v < kViews; ++v) choices[0][v][kRAnkle] = -1;
    prediction.joints = people[0];
    prediction.known.assign(layout.joint_count(), true);
    prediction.known[kRBigToe] = prediction.known[kRSmallToe] = false;
  }

  // Person 0's triangulation from its choice, then the completion; returns joints completed.
  int Complete(TriangulatedSkeleton* observed, FreeMask* unclaimed, const AssociationOptions& o = {}) {
    *observed = TriangulateSkeleton(cameras, graph, choices[0], o.triangulation);
    *unclaimed = UnclaimedCandidates(graph, layout.joint_count(), choices);
    return CompleteUnpredictedJoints(cameras, graph, layout.parents, prediction, established, o, unclaimed, &choices[0],
                                     observed);
  }
};

TEST(UnitJointCompletion, UnclaimedCandidatesAreThoseNobodyChose) {
  Scene scene;
  const FreeMask unclaimed = UnclaimedCandidates(scene.graph, scene.layout.joint_count(), scene.choices);
  for (int v = 0; v < kViews; ++v) {
    EXPECT_EQ(unclaimed[v][kRAnkle][scene.projected.index[v][0][kRAnkle]], v >= 2) << "view " << v;
    EXPECT_FALSE(unclaimed[v][kRBigToe][scene.projected.index[v][1][kRBigToe]]);
    EXPECT_EQ(unclaimed[v][kRBigToe][scene.projected.index[v][0][kRBigToe]], v > 0) << "view " << v;
  }
}

TEST(UnitJointCompletion, AToeOneViewPlacedIsTriangulatedWithTheViewsThatMissedItsAnkle) {
  Scene scene;
  TriangulatedSkeleton observed;
  FreeMask unclaimed;
  // The big toe, then the small toe, whose neighbour the big toe has just become.
  ASSERT_EQ(scene.Complete(&observed, &unclaimed), 2);
  for (int j : {kRBigToe, kRSmallToe}) {
    ASSERT_TRUE(observed.valid[j]) << j;
    EXPECT_LT((observed.position.col(j) - scene.people[0].col(j)).norm(), 1e-6) << j;
  }
  for (int v = 0; v < kViews; ++v) {
    const int own = scene.projected.index[v][0][kRBigToe];
    // View 1's ankle candidate placed no toe: its PAF judged that view's toes already.
    const bool used = v != 1;
    EXPECT_EQ(observed.inlier[v][kRBigToe], used) << "view " << v;
    EXPECT_EQ(scene.choices[0][v][kRBigToe], used ? own : -1) << "view " << v;
    EXPECT_EQ(unclaimed[v][kRBigToe][own], !used) << "view " << v;
  }
}

TEST(UnitJointCompletion, PredictedJointsAndJointsWithoutAnEstablishedNeighbourAreLeft) {
  Scene scene;
  TriangulatedSkeleton observed;
  FreeMask unclaimed;
  scene.prediction.known[kRBigToe] = true;  // tracking had its chance at this joint
  EXPECT_EQ(scene.Complete(&observed, &unclaimed), 0);
  EXPECT_FALSE(observed.valid[kRBigToe]);
  scene.prediction.known[kRBigToe] = false;
  scene.established[kRAnkle] = false;  // a fresh birth's ankle: nothing to attach the toe to
  EXPECT_EQ(scene.Complete(&observed, &unclaimed), 0);
  EXPECT_FALSE(observed.valid[kRBigToe]);
  scene.established[kRAnkle] = true;
  for (int v = 0; v < kViews; ++v) scene.choices[0][v][kRAnkle] = -1;  // no ankle at all
  EXPECT_EQ(scene.Complete(&observed, &unclaimed), 0);
  EXPECT_FALSE(observed.valid[kRBigToe]);
}

TEST(UnitJointCompletion, WithoutAnOwnCandidateEnoughViewsMustAgree) {
  Scene scene;
  scene.choices[0][0][kRBigToe] = -1;  // now views 0 and 1 judged by the ankle, 2 and 3 offer
  TriangulatedSkeleton observed;
  FreeMask unclaimed;
  EXPECT_EQ(scene.Complete(&observed, &unclaimed), 0) << "two views, three needed";
  EXPECT_FALSE(observed.valid[kRBigToe]);
  AssociationOptions o;
  o.min_completion_views = 2;
  EXPECT_EQ(scene.Complete(&observed, &unclaimed, o), 2) << "both toes";
  EXPECT_TRUE(observed.valid[kRBigToe]);
}

TEST(UnitJointCompletion, AnotherPersonsUnclaimedToeIsNotTaken) {
  Scene scene;
  // Person 1 left its toe unclaimed, and person 0's own toe was missed in views 1-3.
  for (int v = 0; v < kViews; ++v) scene.choices[1][v][kRBigToe] = -1;
  for (int v = 1; v < kViews; ++v) {
    const int own = scene.projected.index[v][0][kRBigToe];
    scene.choices[0][v][kRBigToe] = -1;
    scene.choices.push_back(std::vector<std::vector<int>>(kViews, std::vector<int>(25, -1)));
    scene.choices.back()[v][kRBigToe] = own;  // claimed by somebody else: not on offer
  }
  TriangulatedSkeleton observed;
  FreeMask unclaimed;
  EXPECT_EQ(scene.Complete(&observed, &unclaimed), 0);
  EXPECT_FALSE(observed.valid[kRBigToe]);
}

}  // namespace
}  // namespace tcap
