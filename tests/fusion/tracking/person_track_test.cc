#include "fusion/tracking/person_track.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kMidHip;
using unit::kNeck;
using unit::kNose;
using unit::kRElbow;
using unit::kRShoulder;
using unit::kRWrist;
constexpr int kLShoulder = 5, kLElbow = 6, kRHip = 9, kRKnee = 10;
constexpr int kViews = 3;

AssociationOptions Options() {
  AssociationOptions o;
  o.smoothing = false;  // raw triangulations, so positions are exact
  o.joint_hold_frames = 2;
  o.bone_min_samples = 1;
  return o;
}

/// A triangulation of `X` with the joints `joints` (all when empty) valid, each seen in
/// the first `views` views.
TriangulatedSkeleton Observed(const Eigen::Matrix3Xd& X, std::vector<int> joints = {}, int views = 2,
                              double quality = 0.8) {
  TriangulatedSkeleton s = EmptyTriangulatedSkeleton(kViews, static_cast<int>(X.cols()));
  if (joints.empty())
    for (int j = 0; j < X.cols(); ++j) joints.push_back(j);
  for (int j : joints) {
    s.position.col(j) = X.col(j);
    s.quality[j] = quality;
    s.valid[j] = true;
    ++s.valid_count;
    for (int v = 0; v < views; ++v) s.inlier[v][j] = true;
  }
  return s;
}

std::vector<int> AllBut(std::initializer_list<int> missing) {
  std::vector<int> joints;
  for (int j = 0; j < Body25Layout().joint_count(); ++j)
    if (std::find(missing.begin(), missing.end(), j) == missing.end()) joints.push_back(j);
  return joints;
}

TEST(UnitPersonTrack, AFreshTrackKnowsNothing) {
  const PersonTrack track(3, Body25Layout(), Options());
  EXPECT_EQ(track.id(), 3);
  EXPECT_EQ(track.missed_frames(), 0);
  const Skeleton3D out = track.Output();
  EXPECT_EQ(out.id, 3);
  ASSERT_EQ(out.joints.cols(), 25);
  const PersonPrediction p = track.Predict(Options());
  for (int j = 0; j < 25; ++j) {
    EXPECT_FALSE(track.Knows(j));
    EXPECT_EQ(out.joints(3, j), 0.0);
    EXPECT_FALSE(p.known[j]);
    EXPECT_GT(track.MultiViewAge(j), 1000);
  }
  EXPECT_EQ(track.SharedJoints(Observed(unit::Person(0, 0))), 0);
  EXPECT_TRUE(std::isinf(track.MeanDistance(Observed(unit::Person(0, 0)))));
}

TEST(UnitPersonTrack, UpdateOutputsTheObservedJointsWithTheirQuality) {
  const AssociationOptions o = Options();
  PersonTrack track(7, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0.5, -0.2);
  track.Update(Observed(X, {}, 2, 0.8), o);
  const Skeleton3D out = track.Output();
  EXPECT_EQ(out.id, 7);
  for (int j = 0; j < 25; ++j) {
    EXPECT_TRUE(track.Knows(j));
    EXPECT_LT((out.joints.col(j).head<3>() - X.col(j)).norm(), 1e-12) << j;
    EXPECT_DOUBLE_EQ(out.joints(3, j), 0.8) << j;
  }
  PersonTrack other(9, Body25Layout(), o);
  track.TakeIdentity(other);
  EXPECT_EQ(track.id(), 9);
  EXPECT_EQ(track.Output().id, 9);
}

TEST(UnitPersonTrack, SmoothedFirstUpdatePassesThrough) {
  AssociationOptions o = Options();
  o.smoothing = true;
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(1.0, 1.0);
  track.Update(Observed(X), o);
  for (int j = 0; j < 25; ++j) EXPECT_LT((track.Position(j) - X.col(j)).norm(), 1e-12);
  // A second, moved observation is smoothed: the output lands between the two.
  const Eigen::Vector3d d(0.2, 0, 0);
  track.Update(Observed(X.colwise() + d), o);
  const double moved = (track.Position(kNeck) - X.col(kNeck)).x();
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 0.2);
}

TEST(UnitPersonTrack, RefineReplacesAJointSeenThisFrameAndSmoothsFromIt) {
  AssociationOptions o = Options();
  o.smoothing = true;
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(1.0, 1.0);
  track.Update(Observed(X, AllBut({kNose})), o);
  const Eigen::Vector3d better = X.col(kRWrist) + Eigen::Vector3d(0.0, 0.03, 0.0);
  EXPECT_TRUE(track.Refine(kRWrist, better));
  EXPECT_LT((track.Position(kRWrist) - better).norm(), 1e-12);
  EXPECT_FALSE(track.Refine(kNose, X.col(kNose)));  // not seen this frame
  EXPECT_FALSE(track.Refine(kRWrist, Eigen::Vector3d(NAN, 0, 0)));
  // The next observation is smoothed against the refined estimate, not the replaced one.
  track.Update(Observed(X, AllBut({kNose})), o);
  const double y = track.Position(kRWrist).y() - X(1, kRWrist);
  EXPECT_GT(y, 0.0);
  EXPECT_LT(y, 0.03);
  track.MarkMissed();
  EXPECT_FALSE(track.Refine(kRWrist, better));  // a missed frame has nothing to refine
}

TEST(UnitPersonTrack, AHeldJointHasHalfConfidenceWhileHeld) {
  const AssociationOptions o = Options();  // joint_hold_frames = 2
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {}, 2, 0.8), o);
  for (int frame = 1; frame <= o.joint_hold_frames; ++frame) {
    track.Update(Observed(X, AllBut({kRWrist})), o);
    EXPECT_TRUE(track.Knows(kRWrist)) << frame;
    EXPECT_DOUBLE_EQ(track.Output().joints(3, kRWrist), 0.4) << frame;
    EXPECT_DOUBLE_EQ(track.Output().joints(3, kRElbow), 0.8) << frame;
    EXPECT_TRUE(track.Predict(o).known[kRWrist]) << frame;
  }
  // Past the hold, the prediction no longer offers the joint.
  track.Update(Observed(X, AllBut({kRWrist})), o);
  EXPECT_FALSE(track.Predict(o).known[kRWrist]);
  EXPECT_TRUE(track.Predict(o).known[kRElbow]);
  // Seen again: full confidence.
  track.Update(Observed(X, {}, 2, 0.6), o);
  EXPECT_DOUBLE_EQ(track.Output().joints(3, kRWrist), 0.6);
  EXPECT_TRUE(track.Predict(o).known[kRWrist]);
}

TEST(UnitPersonTrack, AForgottenJointIsUnknownAtOnceAndLearntAgainWhenSeen) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X), o);
  track.Forget(kNose);
  EXPECT_FALSE(track.Knows(kNose));
  EXPECT_FALSE(track.Predict(o).known[kNose]);
  EXPECT_EQ(track.Output().joints(3, kNose), 0.0);
  EXPECT_GT(track.MultiViewAge(kNose), 1000);
  EXPECT_TRUE(track.Knows(kNeck));
  track.Update(Observed(X, AllBut({kNose})), o);
  EXPECT_FALSE(track.Knows(kNose)) << "not held after being forgotten";
  track.Update(Observed(X), o);
  EXPECT_TRUE(track.Knows(kNose));
  EXPECT_LT((track.Position(kNose) - X.col(kNose)).norm(), 1e-12);
}

// PersonTrack's contract: "a joint without evidence is held for joint_hold_frames frames
// ... after which it is unknown until seen again", and Output() gives "0 for unknown ones".
TEST(UnitPersonTrack, AJointIsUnknownAfterJointHoldFrames) {
  const AssociationOptions o = Options();  // joint_hold_frames = 2
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {}, 2, 0.8), o);
  for (int frame = 1; frame <= o.joint_hold_frames + 1; ++frame) track.Update(Observed(X, AllBut({kRWrist})), o);
  EXPECT_EQ(track.Output().joints(3, kRWrist), 0.0) << "confidence after the hold ran out";
  EXPECT_FALSE(track.Knows(kRWrist));

  // The same through missed frames: every joint ages.
  PersonTrack missed(1, Body25Layout(), o);
  missed.Update(Observed(X, {}, 2, 0.8), o);
  missed.MarkMissed();
  EXPECT_DOUBLE_EQ(missed.Output().joints(3, kNeck), 0.4);
  for (int i = 0; i < o.joint_hold_frames; ++i) missed.MarkMissed();
  EXPECT_EQ(missed.Output().joints(3, kNeck), 0.0);
}

TEST(UnitPersonTrack, MissedFramesAgeEveryJoint) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  track.Update(Observed(unit::Person(0, 0)), o);
  track.MarkMissed();
  EXPECT_EQ(track.missed_frames(), 1);
  EXPECT_DOUBLE_EQ(track.Output().joints(3, kNeck), 0.4);
  EXPECT_TRUE(track.Predict(o).known[kNeck]);
  track.MarkMissed();
  EXPECT_TRUE(track.Predict(o).known[kNeck]);
  track.MarkMissed();  // 3 > joint_hold_frames
  for (int j = 0; j < 25; ++j) EXPECT_FALSE(track.Predict(o).known[j]) << j;
  track.Update(Observed(unit::Person(0, 0)), o);
  EXPECT_EQ(track.missed_frames(), 0);
}

TEST(UnitPersonTrack, AHeldJointMovesRigidlyWithItsParent) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X), o);
  const double forearm = (X.col(kRWrist) - X.col(kRElbow)).norm();

  // The elbow moves, the wrist is unseen: the wrist follows the elbow.
  const Eigen::Vector3d d(0.10, -0.05, 0.02);
  X.col(kRElbow) += d;
  track.Update(Observed(X, AllBut({kRWrist})), o);
  EXPECT_LT((track.Position(kRWrist) - (X.col(kRWrist) + d)).norm(), 1e-12);
  EXPECT_NEAR((track.Position(kRWrist) - track.Position(kRElbow)).norm(), forearm, 1e-12);
  // It also inherits the parent's velocity.
  const PersonPrediction p = track.Predict(o);
  EXPECT_LT(((p.joints.col(kRWrist) - track.Position(kRWrist)) - (p.joints.col(kRElbow) - track.Position(kRElbow))).norm(),
            1e-12);
  EXPECT_GT((p.joints.col(kRWrist) - track.Position(kRWrist)).norm(), 1e-3);

  // The whole body moves, elbow and wrist unseen: both ride with the shoulder.
  const Eigen::Vector3d e(-0.2, 0.1, 0.0);
  const Eigen::Vector3d elbow_before = track.Position(kRElbow), wrist_before = track.Position(kRWrist);
  const double held_upper_arm = (elbow_before - track.Position(kRShoulder)).norm();
  X.colwise() += e;
  track.Update(Observed(X, AllBut({kRElbow, kRWrist})), o);
  EXPECT_LT((track.Position(kRElbow) - (elbow_before + e)).norm(), 1e-12);
  EXPECT_LT((track.Position(kRWrist) - (wrist_before + e)).norm(), 1e-12);
  EXPECT_NEAR((track.Position(kRWrist) - track.Position(kRElbow)).norm(), forearm, 1e-12);
  EXPECT_NEAR((track.Position(kRElbow) - track.Position(kRShoulder)).norm(), held_upper_arm, 1e-12);
}

TEST(UnitPersonTrack, PredictionExtrapolatesTheVelocity) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X), o);
  // One observation: no velocity yet, the prediction is the position.
  for (int j = 0; j < 25; ++j) EXPECT_LT((track.Predict(o).joints.col(j) - X.col(j)).norm(), 1e-12);

  const Eigen::Vector3d d(0.04, 0.02, 0.0);  // per frame
  const Eigen::Matrix3Xd X1 = X.colwise() + d;
  track.Update(Observed(X1), o);
  const Eigen::Vector3d step = track.Predict(o).joints.col(kNeck) - X1.col(kNeck);
  EXPECT_GT(step.dot(d), 0.0);
  EXPECT_LT(step.cross(d).norm(), 1e-12);  // along the motion
  EXPECT_LE(step.norm(), d.norm() + 1e-12);
  // Every unseen frame extrapolates one more step.
  track.MarkMissed();
  EXPECT_LT((track.Predict(o).joints.col(kNeck) - (X1.col(kNeck) + 2 * step)).norm(), 1e-12);
  track.MarkMissed();
  EXPECT_LT((track.Predict(o).joints.col(kNeck) - (X1.col(kNeck) + 3 * step)).norm(), 1e-12);
}

TEST(UnitPersonTrack, VelocityIsPerFrameAcrossAGap) {
  const AssociationOptions o = Options();
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  const Eigen::Vector3d d(0.03, 0.0, 0.01);
  // Continuous: the wrist moves by d every frame.
  PersonTrack continuous(0, Body25Layout(), o);
  continuous.Update(Observed(X), o);
  Eigen::Matrix3Xd Xc = X;
  Xc.col(kRWrist) += d;
  continuous.Update(Observed(Xc), o);
  const Eigen::Vector3d v_continuous = continuous.Predict(o).joints.col(kRWrist) - continuous.Position(kRWrist);
  // With a gap: unseen for a frame, then seen 2 d away.
  PersonTrack gap(1, Body25Layout(), o);
  gap.Update(Observed(X), o);
  gap.Update(Observed(X, AllBut({kRWrist})), o);
  Eigen::Matrix3Xd Xg = X;
  Xg.col(kRWrist) += 2 * d;
  gap.Update(Observed(Xg), o);
  const Eigen::Vector3d v_gap = gap.Predict(o).joints.col(kRWrist) - gap.Position(kRWrist);
  EXPECT_GT(v_continuous.norm(), 1e-3);
  EXPECT_LT((v_gap - v_continuous).norm(), 1e-12);
}

TEST(UnitPersonTrack, MultiViewAgeCountsFramesSinceTwoViews) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {}, /*views=*/2), o);
  EXPECT_EQ(track.MultiViewAge(kRWrist), 0);
  TriangulatedSkeleton one_view = Observed(X);
  for (int v = 1; v < kViews; ++v) one_view.inlier[v][kRWrist] = false;
  track.Update(one_view, o);
  EXPECT_EQ(track.MultiViewAge(kRWrist), 1);  // valid, but one view
  EXPECT_EQ(track.MultiViewAge(kRElbow), 0);
  // Inlier flags of an invalid joint do not count.
  TriangulatedSkeleton invalid = Observed(X);
  invalid.valid[kRWrist] = false;
  --invalid.valid_count;
  track.Update(invalid, o);
  EXPECT_EQ(track.MultiViewAge(kRWrist), 2);
  track.MarkMissed();
  EXPECT_EQ(track.MultiViewAge(kRWrist), 3);
  EXPECT_EQ(track.MultiViewAge(kRElbow), 1);
  track.Update(Observed(X, {}, /*views=*/3), o);
  EXPECT_EQ(track.MultiViewAge(kRWrist), 0);
}

TEST(UnitPersonTrack, RecordBonesLearnsOnlyFromMultiViewJoints) {
  const AssociationOptions o = Options();  // bone_min_samples = 1
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  TriangulatedSkeleton s = Observed(X, AllBut({kNose}), 2);
  for (int v = 1; v < kViews; ++v) s.inlier[v][kRWrist] = s.inlier[v][kLShoulder] = false;
  s.inlier[0][kNose] = s.inlier[1][kNose] = true;  // flags of an invalid joint
  track.RecordBones(s);
  const BoneLengths& bones = track.bones();
  ASSERT_TRUE(bones.Expected(kRElbow).has_value());
  EXPECT_NEAR(*bones.Expected(kRElbow), (X.col(kRElbow) - X.col(kRShoulder)).norm(), 1e-12);
  EXPECT_NEAR(*bones.Expected(kNeck), (X.col(kNeck) - X.col(kMidHip)).norm(), 1e-12);
  EXPECT_FALSE(bones.Expected(kMidHip).has_value());    // the root has no bone
  EXPECT_FALSE(bones.Expected(kRWrist).has_value());    // the joint has one view
  EXPECT_FALSE(bones.Expected(kLShoulder).has_value());  // likewise
  EXPECT_FALSE(bones.Expected(kLElbow).has_value());    // its parent has one view
  EXPECT_FALSE(bones.Expected(kNose).has_value());      // invalid
  EXPECT_FALSE(bones.Expected(15).has_value());         // REye: its parent, the nose, is invalid
}

TEST(UnitPersonTrack, MergeFragmentFillsOnlyMissingJoints) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {}, 2, 0.8), o);
  track.Update(Observed(X, AllBut({kRWrist, kLElbow, kRKnee}), 2, 0.8), o);  // three held joints
  const Eigen::Vector3d shift(0.05, 0.05, 0.05);
  const TriangulatedSkeleton fragment = Observed(X.colwise() + shift, {kRElbow, kRWrist, kLElbow}, 2, 0.6);
  track.MergeFragment(fragment);
  EXPECT_LT((track.Position(kRElbow) - X.col(kRElbow)).norm(), 1e-12);  // seen this frame: kept
  EXPECT_LT((track.Position(kRWrist) - (X.col(kRWrist) + shift)).norm(), 1e-12);
  EXPECT_LT((track.Position(kLElbow) - (X.col(kLElbow) + shift)).norm(), 1e-12);
  const Skeleton3D out = track.Output();
  EXPECT_DOUBLE_EQ(out.joints(3, kRElbow), 0.8);
  EXPECT_DOUBLE_EQ(out.joints(3, kRWrist), 0.6);  // seen now, through the fragment
  EXPECT_DOUBLE_EQ(out.joints(3, kLElbow), 0.6);
  EXPECT_DOUBLE_EQ(out.joints(3, kRKnee), 0.4);  // still held
  // A merged joint starts without velocity.
  EXPECT_LT((track.Predict(o).joints.col(kRWrist) - track.Position(kRWrist)).norm(), 1e-12);

  // A joint the track never knew is filled too.
  PersonTrack partial(1, Body25Layout(), o);
  partial.Update(Observed(X, {kNeck, kMidHip, kRShoulder}), o);
  EXPECT_FALSE(partial.Knows(kRElbow));
  partial.MergeFragment(Observed(X, {kRElbow, kNeck}));
  EXPECT_TRUE(partial.Knows(kRElbow));
  EXPECT_LT((partial.Position(kRElbow) - X.col(kRElbow)).norm(), 1e-12);
}

TEST(UnitPersonTrack, SharedJointsMeanDistanceAndCentroid) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(1.0, 2.0);
  track.Update(Observed(X, {kNeck, kRShoulder, kRElbow, kMidHip}), o);
  const Eigen::Vector3d centroid = (X.col(kNeck) + X.col(kRShoulder) + X.col(kRElbow) + X.col(kMidHip)) / 4;
  EXPECT_LT((track.Centroid() - centroid).norm(), 1e-12);

  Eigen::Matrix3Xd Y = X;
  Y.col(kRShoulder) += Eigen::Vector3d(0.3, 0.4, 0.0);  // 0.5 m off
  Y.col(kRElbow) += Eigen::Vector3d(0.0, 0.0, 1.0);     // 1.0 m off
  const TriangulatedSkeleton other = Observed(Y, {kRShoulder, kRElbow, kRWrist});
  EXPECT_EQ(track.SharedJoints(other), 2);
  EXPECT_NEAR(track.MeanDistance(other), 0.75, 1e-12);
  const TriangulatedSkeleton disjoint = Observed(Y, {kRWrist, kRKnee});
  EXPECT_EQ(track.SharedJoints(disjoint), 0);
  EXPECT_EQ(track.MeanDistance(disjoint), std::numeric_limits<double>::infinity());
}

TEST(UnitPersonTrack, ExpiredJointsNoLongerCountAsKnownButStillLocateThePerson) {
  const AssociationOptions o = Options();  // joint_hold_frames = 2
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {kNeck, kRShoulder, kRElbow, kRWrist, kMidHip}), o);
  for (int i = 0; i <= o.joint_hold_frames; ++i) track.Update(Observed(X, {kNeck, kRShoulder, kMidHip}), o);
  ASSERT_FALSE(track.Knows(kRElbow));
  // Not shared, not compared, and free to be adjoined again.
  EXPECT_EQ(track.SharedJoints(Observed(X, {kNeck, kRElbow, kRWrist})), 1);
  Eigen::Matrix3Xd Y = X;
  Y.col(kRElbow) += Eigen::Vector3d(0, 0, 3.0);
  EXPECT_NEAR(track.MeanDistance(Observed(Y, {kNeck, kRElbow})), 0.0, 1e-12);
  EXPECT_TRUE(track.Adjoins(Observed(X, {kRElbow}), Body25Layout().limbs, 0.7));
  // The centroid still uses every joint's last estimate (where the person was last seen).
  const Eigen::Vector3d centroid =
      (X.col(kNeck) + X.col(kRShoulder) + X.col(kRElbow) + X.col(kRWrist) + X.col(kMidHip)) / 5;
  EXPECT_LT((track.Centroid() - centroid).norm(), 1e-12);
}

TEST(UnitPersonTrack, TakeIdentityKeepsTheLostPersonsBones) {
  const AssociationOptions o = Options();  // bone_min_samples = 1
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  PersonTrack lost(4, Body25Layout(), o);
  lost.RecordBones(Observed(X));
  PersonTrack born(9, Body25Layout(), o);
  ASSERT_FALSE(born.bones().Expected(kRElbow).has_value());
  born.TakeIdentity(lost);
  EXPECT_EQ(born.id(), 4);
  ASSERT_TRUE(born.bones().Expected(kRElbow).has_value());
  EXPECT_NEAR(*born.bones().Expected(kRElbow), (X.col(kRElbow) - X.col(kRShoulder)).norm(), 1e-12);
}

TEST(UnitPersonTrack, AdjoinsNeedsAShortLimbToAJointTheTrackLacks) {
  const AssociationOptions o = Options();
  PersonTrack track(0, Body25Layout(), o);
  const Eigen::Matrix3Xd X = unit::Person(0, 0);
  track.Update(Observed(X, {kNeck, kRShoulder, kRElbow, kMidHip}), o);
  const auto& limbs = Body25Layout().limbs;
  const double forearm = (X.col(kRWrist) - X.col(kRElbow)).norm();

  // The wrist joins the known elbow through limb (3, 4).
  EXPECT_TRUE(track.Adjoins(Observed(X, {kRWrist}), limbs, 0.7));
  EXPECT_FALSE(track.Adjoins(Observed(X, {kRWrist}), limbs, 0.9 * forearm));
  Eigen::Matrix3Xd far = X;
  far.col(kRWrist) += Eigen::Vector3d(2, 0, 0);
  EXPECT_FALSE(track.Adjoins(Observed(far, {kRWrist}), limbs, 0.7));
  // Every joining limb must be short: the wrist is fine but the hip is 2 m from MidHip.
  Eigen::Matrix3Xd hip_far = X;
  hip_far.col(kRHip) += Eigen::Vector3d(0, 2, 0);
  EXPECT_FALSE(track.Adjoins(Observed(hip_far, {kRWrist, kRHip}), limbs, 0.7));
  // No joining limb: a joint the track already knows, or one not next to any known joint.
  EXPECT_FALSE(track.Adjoins(Observed(X, {kRShoulder}), limbs, 0.7));
  EXPECT_FALSE(track.Adjoins(Observed(X, {kRKnee}), limbs, 0.7));
}

}  // namespace
}  // namespace tcap
