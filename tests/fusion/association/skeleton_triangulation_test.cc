#include "fusion/association/skeleton_triangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kRElbow;
using unit::kRWrist;
constexpr int kViews = 4;

struct Scene {
  std::vector<Camera> cameras = unit::Rig(kViews);
  const SkeletonLayout& layout = Body25Layout();
  Eigen::Matrix3Xd X = unit::Person(0.3, -0.2, 0.7);
  unit::ProjectedFrame pf = unit::ProjectPeople(cameras, layout, {X}, unit::OwnerPaf(1.0, 0.0));
  /// choice[v][j]: the person's candidate in every view.
  std::vector<std::vector<int>> Choice() const {
    std::vector<std::vector<int>> c;
    for (int v = 0; v < kViews; ++v) c.push_back(pf.index[v][0]);
    return c;
  }
  /// Moves the candidate of `joint` in `view` by `offset` pixels.
  void Displace(int view, int joint, const Eigen::Vector2d& offset) {
    pf.frame[view].candidates[joint][pf.index[view][0][joint]].pixel += offset;
  }
};

TEST(UnitSkeletonTriangulation, EmptySkeletonIsShapedAndInvalid) {
  const TriangulatedSkeleton s = EmptyTriangulatedSkeleton(3, 17);
  EXPECT_EQ(s.position.cols(), 17);
  EXPECT_EQ(s.quality.size(), 17);
  EXPECT_EQ(s.valid, std::vector<bool>(17, false));
  EXPECT_EQ(s.valid_count, 0);
  ASSERT_EQ(s.inlier.size(), 3u);
  for (const auto& row : s.inlier) EXPECT_EQ(row, std::vector<bool>(17, false));
  EXPECT_EQ(s.quality.sum(), 0.0);
}

TEST(UnitSkeletonTriangulation, ExactProjectionsRecoverTheSkeleton) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.Choice(), TriangulationOptions{});
  EXPECT_EQ(s.valid_count, 25);
  for (int j = 0; j < 25; ++j) {
    ASSERT_TRUE(s.valid[j]) << j;
    EXPECT_LT((s.position.col(j) - scene.X.col(j)).norm(), 1e-6) << j;
    EXPECT_GT(s.quality[j], 0.9) << j;
    for (int v = 0; v < kViews; ++v) EXPECT_TRUE(s.inlier[v][j]) << v << " " << j;
  }
}

TEST(UnitSkeletonTriangulation, JointsWithFewerThanTwoViewsAreInvalid) {
  const Scene scene;
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  std::vector<std::vector<int>> choice = scene.Choice();
  for (int v = 1; v < kViews; ++v) choice[v][kRWrist] = -1;  // one view
  for (int v = 0; v < kViews; ++v) choice[v][kRElbow] = -1;  // none
  const TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, choice, TriangulationOptions{});
  EXPECT_EQ(s.valid_count, 23);
  for (int j : {kRWrist, kRElbow}) {
    EXPECT_FALSE(s.valid[j]) << j;
    EXPECT_EQ(s.quality[j], 0.0) << j;
    for (int v = 0; v < kViews; ++v) EXPECT_FALSE(s.inlier[v][j]) << v << " " << j;
  }
  EXPECT_TRUE(s.valid[unit::kRShoulder]);
  // Two views suffice.
  choice[2][kRWrist] = scene.pf.index[2][0][kRWrist];
  const TriangulatedSkeleton two = TriangulateSkeleton(scene.cameras, graph, choice, TriangulationOptions{});
  ASSERT_TRUE(two.valid[kRWrist]);
  EXPECT_LT((two.position.col(kRWrist) - scene.X.col(kRWrist)).norm(), 1e-6);
  EXPECT_TRUE(two.inlier[0][kRWrist] && two.inlier[2][kRWrist]);
  EXPECT_FALSE(two.inlier[1][kRWrist] || two.inlier[3][kRWrist]);
}

TEST(UnitSkeletonTriangulation, OutlierFlagsLandOnTheRightView) {
  Scene scene;
  scene.Displace(2, kRWrist, Eigen::Vector2d(120, -80));  // far beyond the 30 px threshold
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  std::vector<std::vector<int>> choice = scene.Choice();
  choice[0][kRWrist] = -1;  // so observation indices differ from view indices
  const TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, choice, TriangulationOptions{});
  ASSERT_TRUE(s.valid[kRWrist]);
  EXPECT_LT((s.position.col(kRWrist) - scene.X.col(kRWrist)).norm(), 1e-6);
  EXPECT_FALSE(s.inlier[0][kRWrist]);
  EXPECT_TRUE(s.inlier[1][kRWrist]);
  EXPECT_FALSE(s.inlier[2][kRWrist]);
  EXPECT_TRUE(s.inlier[3][kRWrist]);
}

TEST(UnitSkeletonTriangulation, TriangulateJointLeavesOutExcludedViews) {
  Scene scene;
  scene.Displace(0, kRWrist, Eigen::Vector2d(20, 15));  // 25 px: still an inlier
  const CandidateGraph graph(scene.cameras, scene.layout, scene.pf.frame);
  const std::vector<std::vector<int>> choice = scene.Choice();
  TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, choice, TriangulationOptions{});
  ASSERT_TRUE(s.valid[kRWrist]);
  ASSERT_TRUE(s.inlier[0][kRWrist]);
  const double error_all = (s.position.col(kRWrist) - scene.X.col(kRWrist)).norm();
  EXPECT_GT(error_all, 1e-3);
  const Eigen::Vector3d elbow = s.position.col(kRElbow);

  TriangulateJoint(scene.cameras, graph, choice, kRWrist, {false, true, true, true}, TriangulationOptions{}, &s);
  ASSERT_TRUE(s.valid[kRWrist]);
  EXPECT_LT((s.position.col(kRWrist) - scene.X.col(kRWrist)).norm(), 1e-6);
  EXPECT_FALSE(s.inlier[0][kRWrist]);
  for (int v = 1; v < kViews; ++v) EXPECT_TRUE(s.inlier[v][kRWrist]) << v;
  EXPECT_EQ(s.valid_count, 25);
  EXPECT_GT(s.quality[kRWrist], 0.9);
  EXPECT_EQ(s.position.col(kRElbow), elbow);  // other joints untouched
  EXPECT_TRUE(s.inlier[0][kRElbow]);

  // Too few views left: the joint becomes invalid and the count drops.
  TriangulateJoint(scene.cameras, graph, choice, kRWrist, {false, true, false, false}, TriangulationOptions{}, &s);
  EXPECT_FALSE(s.valid[kRWrist]);
  EXPECT_EQ(s.quality[kRWrist], 0.0);
  EXPECT_EQ(s.valid_count, 24);
  for (int v = 0; v < kViews; ++v) EXPECT_FALSE(s.inlier[v][kRWrist]) << v;
  // Re-triangulating an invalid joint does not count it twice.
  TriangulateJoint(scene.cameras, graph, choice, kRWrist, {false, false, false, false}, TriangulationOptions{}, &s);
  EXPECT_EQ(s.valid_count, 24);
  TriangulateJoint(scene.cameras, graph, choice, kRWrist, {true, true, true, true}, TriangulationOptions{}, &s);
  EXPECT_EQ(s.valid_count, 25);
}


/// The joints of `X` as one frame's triangulation, every joint valid.
TriangulatedSkeleton Observed(const Eigen::Matrix3Xd& X) {
  TriangulatedSkeleton s = EmptyTriangulatedSkeleton(kViews, static_cast<int>(X.cols()));
  s.position = X;
  s.valid.assign(X.cols(), true);
  s.valid_count = static_cast<int>(X.cols());
  return s;
}

TEST(UnitSkeletonTriangulation, TwoTracksFollowOnePersonWhenMostSharedJointsCoincideThoughSomeAreFarOff) {
  const Eigen::Matrix3Xd X = unit::Person(0.0, 0.0);
  // A duplicate from split views whose parse also took the partner's left arm, shoulder and
  // eye and ear: 5 of 25 joints 0.4 m off, a mean of 8 cm over all, which kept the two apart.
  TriangulatedSkeleton duplicate = Observed(X);
  for (int j : {5, 6, 7, 15, 17}) duplicate.position.col(j) += Eigen::Vector3d(0.4, 0.0, 0.0);
  EXPECT_TRUE(FollowOnePerson(Observed(X), duplicate, 0.08));
  // Two people hugging: hands and a shoulder within 8 cm, the rest 0.2-0.4 m apart.
  TriangulatedSkeleton partner = Observed(X.colwise() + Eigen::Vector3d(0.3, 0.0, 0.0));
  for (int j : {2, 3, 4, 5, 6, 7}) partner.position.col(j) = X.col(j) + Eigen::Vector3d(0.05, 0.0, 0.0);
  EXPECT_FALSE(FollowOnePerson(Observed(X), partner, 0.08));
  // Half the shared joints coinciding is not most of them.
  TriangulatedSkeleton half = Observed(X);
  for (int j = 0; j < 25; j += 2) half.position.col(j) += Eigen::Vector3d(0.3, 0.0, 0.0);
  EXPECT_FALSE(FollowOnePerson(Observed(X), half, 0.08));
}

TEST(UnitSkeletonTriangulation, AnUpperAndALowerBodyThatMeetAtTheHipFollowOnePerson) {
  const Eigen::Matrix3Xd X = unit::Person(0.0, 0.0);
  const std::vector<int> legs = {9, 10, 11, 12, 13, 14, 19, 20, 21, 22, 23, 24};
  TriangulatedSkeleton upper = Observed(X), lower = Observed(X);
  for (int j : legs) DropJoint(j, &upper);  // head, arms, torso down to the mid-hip
  for (int j = 0; j < 25; ++j)
    if (j != unit::kMidHip && std::find(legs.begin(), legs.end(), j) == legs.end()) DropJoint(j, &lower);
  lower.position.col(unit::kMidHip) += Eigen::Vector3d(0.05, 0.0, 0.0);
  EXPECT_TRUE(FollowOnePerson(upper, lower, 0.08));
  // The hips 12 cm apart: two people, the lower body somebody else's.
  lower.position.col(unit::kMidHip) += Eigen::Vector3d(0.07, 0.0, 0.0);
  EXPECT_FALSE(FollowOnePerson(upper, lower, 0.08));
  // Nothing in common: nothing ties the two together.
  DropJoint(unit::kMidHip, &lower);
  EXPECT_FALSE(FollowOnePerson(upper, lower, 0.08));
  // Two whole people in a handshake: the right wrists coincide, the rest is apart.
  TriangulatedSkeleton partner = Observed(X.colwise() + Eigen::Vector3d(0.6, 0.0, 0.0));
  partner.position.col(unit::kRWrist) = X.col(unit::kRWrist) + Eigen::Vector3d(0.03, 0.0, 0.0);
  EXPECT_FALSE(FollowOnePerson(Observed(X), partner, 0.08));
}

}  // namespace
}  // namespace tcap
