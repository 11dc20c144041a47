#include "fusion/association/bone_check.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kRElbow;
using unit::kRShoulder;
using unit::kRWrist;
constexpr int kViews = unit::OnePersonScene::kViews;
constexpr int kJoints = 25;

struct Scene : unit::OnePersonScene {
  /// A track that saw the truth once in all views and learnt every bone from it.
  PersonTrack LearntTrack(const AssociationOptions& o) const {
    PersonTrack track(0, layout, o);
    const FrameDetections frame = Project(X);
    const CandidateGraph graph(cameras, layout, frame);
    const TriangulatedSkeleton s = TriangulateSkeleton(cameras, graph, choice, o.triangulation);
    track.Update(s, o);
    track.RecordBones(s);
    return track;
  }

  double Forearm(const TriangulatedSkeleton& s) const {
    return (s.position.col(kRWrist) - s.position.col(kRElbow)).norm();
  }
};

AssociationOptions Options() {
  AssociationOptions o;
  o.smoothing = false;
  o.bone_min_samples = 1;
  return o;
}

TEST(UnitBoneCheck, ConsistentBonesAreLeftAlone) {
  const Scene scene;
  const AssociationOptions o = Options();
  PersonTrack track = scene.LearntTrack(o);
  ASSERT_TRUE(track.bones().Expected(kRWrist).has_value());
  const FrameDetections frame = scene.Project(scene.X);
  const CandidateGraph graph(scene.cameras, scene.layout, frame);
  TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation);
  const TriangulatedSkeleton before = s;
  EnforceBoneLengths(scene.cameras, graph, scene.choice, scene.order, scene.layout.parents, &track, o, &s);
  EXPECT_EQ(s.valid_count, kJoints);
  EXPECT_EQ(s.position, before.position);
  EXPECT_EQ(s.inlier, before.inlier);
}

TEST(UnitBoneCheck, OneMisleadingViewIsDropped) {
  const Scene scene;
  AssociationOptions o = Options();
  o.bone_tolerance_fraction = 0.05;  // about 13 mm on a 0.26 m forearm
  o.bone_tolerance_min = 0.005;
  PersonTrack track = scene.LearntTrack(o);
  const double forearm = (scene.X.col(kRWrist) - scene.X.col(kRElbow)).norm();
  ASSERT_NEAR(*track.bones().Expected(kRWrist), forearm, 1e-6);
  const double tolerance = std::max(o.bone_tolerance_min, o.bone_tolerance_fraction * forearm);

  // View 0's wrist 25 px further along the forearm: under the 30 px outlier threshold, so the
  // robust 4-view triangulation keeps it, yet the bone comes out too long.
  FrameDetections frame = scene.Project(scene.X);
  auto& wrist = frame[0].candidates[kRWrist][0].pixel;
  const Eigen::Vector2d along = (wrist - frame[0].candidates[kRElbow][0].pixel).normalized();
  wrist += 25.0 * along;
  const CandidateGraph graph(scene.cameras, scene.layout, frame);
  TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation);
  ASSERT_TRUE(s.valid[kRWrist]);
  ASSERT_TRUE(s.inlier[0][kRWrist]) << "the displaced view must survive the robust triangulation";
  ASSERT_GT(std::abs(scene.Forearm(s) - forearm), tolerance) << "the displaced view must stretch the bone";

  const Eigen::Vector3d elbow = s.position.col(kRElbow);
  EnforceBoneLengths(scene.cameras, graph, scene.choice, scene.order, scene.layout.parents, &track, o, &s);
  ASSERT_TRUE(s.valid[kRWrist]);
  EXPECT_LT((s.position.col(kRWrist) - scene.X.col(kRWrist)).norm(), 1e-6);
  EXPECT_FALSE(s.inlier[0][kRWrist]);
  for (int v = 1; v < kViews; ++v) EXPECT_TRUE(s.inlier[v][kRWrist]) << v;
  EXPECT_EQ(s.valid_count, kJoints);
  EXPECT_EQ(s.position.col(kRElbow), elbow);
  EXPECT_TRUE(s.inlier[0][kRElbow]);
}

TEST(UnitBoneCheck, AJointNoViewSubsetCanFixIsDropped) {
  const Scene scene;
  const AssociationOptions o = Options();  // default tolerances: max(0.08 m, 30 %)
  PersonTrack track = scene.LearntTrack(o);
  // Every view sees the wrist at one wrong place, the forearm 50 % too long.
  Eigen::Matrix3Xd detected = scene.X;
  detected.col(kRWrist) = scene.X.col(kRElbow) + 1.5 * (scene.X.col(kRWrist) - scene.X.col(kRElbow));
  const FrameDetections frame = scene.Project(detected);
  const CandidateGraph graph(scene.cameras, scene.layout, frame);
  TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation);
  ASSERT_TRUE(s.valid[kRWrist]);
  EnforceBoneLengths(scene.cameras, graph, scene.choice, scene.order, scene.layout.parents, &track, o, &s);
  EXPECT_FALSE(s.valid[kRWrist]);
  EXPECT_EQ(s.quality[kRWrist], 0.0);
  EXPECT_EQ(s.valid_count, kJoints - 1);
  EXPECT_TRUE(s.valid[kRElbow]);
  EXPECT_TRUE(s.valid[kRShoulder]);
}

TEST(UnitBoneCheck, TheTracksParentStandsInForAnUnseenOne) {
  const Scene scene;
  const AssociationOptions o = Options();
  Eigen::Matrix3Xd detected = scene.X;
  detected.col(kRWrist) = scene.X.col(kRElbow) + 1.5 * (scene.X.col(kRWrist) - scene.X.col(kRElbow));
  const FrameDetections frame = scene.Project(detected);
  const CandidateGraph graph(scene.cameras, scene.layout, frame);
  std::vector<std::vector<int>> choice = scene.choice;
  for (int v = 0; v < kViews; ++v) choice[v][kRElbow] = -1;  // the elbow is not seen this frame

  // The learnt track knows the elbow: the too-long forearm is caught against it.
  TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, choice, o.triangulation);
  ASSERT_FALSE(s.valid[kRElbow]);
  ASSERT_TRUE(s.valid[kRWrist]);
  PersonTrack learnt = scene.LearntTrack(o);
  EnforceBoneLengths(scene.cameras, graph, choice, scene.order, scene.layout.parents, &learnt, o, &s);
  EXPECT_FALSE(s.valid[kRWrist]);
  EXPECT_EQ(s.valid_count, kJoints - 2);

  // A track that never saw the elbow cannot judge the wrist: it stays.
  TriangulatedSkeleton t = TriangulateSkeleton(scene.cameras, graph, choice, o.triangulation);
  PersonTrack unlearnt(1, scene.layout, o);
  EnforceBoneLengths(scene.cameras, graph, choice, scene.order, scene.layout.parents, &unlearnt, o, &t);
  EXPECT_TRUE(t.valid[kRWrist]);
  EXPECT_EQ(t.valid_count, kJoints - 1);
}

TEST(UnitBoneCheck, AnUnlearntBoneOnlyHasToBeShorterThanMaxLimbLength) {
  const Scene scene;
  const AssociationOptions o = Options();  // max_limb_length = 0.7
  PersonTrack fresh(0, scene.layout, o);
  {  // The real skeleton passes.
    const FrameDetections frame = scene.Project(scene.X);
    const CandidateGraph graph(scene.cameras, scene.layout, frame);
    TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation);
    EnforceBoneLengths(scene.cameras, graph, scene.choice, scene.order, scene.layout.parents, &fresh, o, &s);
    EXPECT_EQ(s.valid_count, kJoints);
  }
  // A wrist 0.6 m from the elbow passes, one 1.0 m away is dropped.
  const Eigen::Vector3d down = (scene.X.col(kRWrist) - scene.X.col(kRElbow)).normalized();
  for (const double length : {0.6, 1.0}) {
    Eigen::Matrix3Xd detected = scene.X;
    detected.col(kRWrist) = scene.X.col(kRElbow) + length * down;
    const FrameDetections frame = scene.Project(detected);
    const CandidateGraph graph(scene.cameras, scene.layout, frame);
    TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation);
    ASSERT_TRUE(s.valid[kRWrist]) << length;
    EnforceBoneLengths(scene.cameras, graph, scene.choice, scene.order, scene.layout.parents, &fresh, o, &s);
    EXPECT_EQ(s.valid[kRWrist], length < o.max_limb_length) << length;
    EXPECT_EQ(s.valid_count, length < o.max_limb_length ? kJoints : kJoints - 1) << length;
  }
}

TEST(UnitBoneCheck, AJointWhoseParentIsUnseenIsHeldToItsNearestKnownAncestor) {
  const Scene scene;
  const AssociationOptions o = Options();  // max_limb_length = 0.7
  std::vector<std::vector<int>> choice = scene.choice;
  for (int v = 0; v < kViews; ++v) choice[v][kRShoulder] = -1;  // the shoulder is not seen
  const Eigen::Vector3d neck = scene.X.col(unit::kNeck);
  const Eigen::Vector3d out = (scene.X.col(kRElbow) - neck).normalized();
  const auto checked = [&](const Eigen::Matrix3Xd& detected, PersonTrack* track) {
    const FrameDetections frame = scene.Project(detected);
    const CandidateGraph graph(scene.cameras, scene.layout, frame);
    TriangulatedSkeleton s = TriangulateSkeleton(scene.cameras, graph, choice, o.triangulation);
    EXPECT_TRUE(s.valid[kRElbow]);
    EXPECT_FALSE(s.valid[kRShoulder]);
    EnforceBoneLengths(scene.cameras, graph, choice, scene.order, scene.layout.parents, track, o, &s);
    return s;
  };
  // A fresh track: the elbow may lie up to two unlearnt bones (1.4 m) from the neck.
  for (const double distance : {0.0, 1.2, 2.0}) {
    Eigen::Matrix3Xd detected = scene.X;
    if (distance > 0) detected.col(kRElbow) = neck + distance * out;
    PersonTrack fresh(0, scene.layout, o);
    const TriangulatedSkeleton s = checked(detected, &fresh);
    EXPECT_EQ(s.valid[kRElbow], distance < 2 * o.max_limb_length) << distance;
  }
  // A track that learnt this body (its shoulder forgotten, as after a long occlusion): the
  // two learnt bones plus their tolerances reach well under 1.2 m.
  PersonTrack learnt = scene.LearntTrack(o);
  PersonTrack forgetful(1, scene.layout, o);
  forgetful.TakeIdentity(learnt);
  Eigen::Matrix3Xd detected = scene.X;
  detected.col(kRElbow) = neck + 1.2 * out;
  EXPECT_FALSE(checked(detected, &forgetful).valid[kRElbow]);
  EXPECT_TRUE(checked(scene.X, &forgetful).valid[kRElbow]);
}

TEST(UnitBoneCheck, ABodyIsContradictedByItsLongBonesNotByOneOddBoneOrTheFace) {
  const Scene scene;
  const AssociationOptions o = Options();
  const PersonTrack track = scene.LearntTrack(o);
  const auto contradicts = [&](const Eigen::Matrix3Xd& detected) {
    const FrameDetections frame = scene.Project(detected);
    const CandidateGraph graph(scene.cameras, scene.layout, frame);
    return ContradictsBody(track, TriangulateSkeleton(scene.cameras, graph, scene.choice, o.triangulation),
                           scene.layout.parents, o);
  };
  EXPECT_FALSE(contradicts(scene.X));
  // One wrist 0.2 m past its forearm: this frame's association error, not another body.
  Eigen::Matrix3Xd odd = scene.X;
  odd.col(kRWrist) += 0.2 * (scene.X.col(kRWrist) - scene.X.col(kRElbow)).normalized();
  EXPECT_FALSE(contradicts(odd));
  // Eyes and ears 0.15 m above the nose: two short bones, a small share of the body.
  Eigen::Matrix3Xd face = scene.X;
  for (const char* name : {"REye", "LEye", "REar", "LEar"}) face(2, scene.layout.JointIndex(name)) += 0.15;
  EXPECT_FALSE(contradicts(face));
  // A child (1.10 m) where the track learnt an adult (1.75 m).
  BodyState child;
  child.position = Eigen::Vector2d(0.2, 0.1);
  child.heading = 0.4;
  EXPECT_TRUE(contradicts(PoseBody25(1.10, child)));
}

}  // namespace
}  // namespace tcap
