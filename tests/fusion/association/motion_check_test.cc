#include "fusion/association/motion_check.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using unit::kRWrist;
constexpr int kViews = unit::OnePersonScene::kViews;

/// A person tracked at the truth, and this frame's right-wrist candidates per view.
struct Scene : unit::OnePersonScene {
  AssociationOptions options = Options();

  static AssociationOptions Options() {
    AssociationOptions o;
    o.smoothing = false;
    return o;
  }

  /// Detections at the exact projections of `detected`, every candidate with score 0.9.
  FrameDetections Project(const Eigen::Matrix3Xd& detected) const {
    FrameDetections frame = OnePersonScene::Project(detected);
    for (ViewDetections& view : frame)
      for (auto& joint : view.candidates)
        for (JointCandidate& c : joint) c.score = 0.9;
    return frame;
  }

  /// A track that saw the truth in every view (a fresh multi-view estimate of every joint).
  PersonTrack Track() const {
    PersonTrack track(0, layout, options);
    const FrameDetections frame = Project(X);
    const CandidateGraph graph(cameras, layout, frame);
    track.Update(TriangulateSkeleton(cameras, graph, choice, options.triangulation), options);
    return track;
  }

  /// Puts view `v`'s right-wrist candidate at the projection of `at`, with `score`.
  void MoveWrist(FrameDetections* frame, int v, const Eigen::Vector3d& at, double score) const {
    JointCandidate& c = (*frame)[v].candidates[kRWrist][0];
    c.pixel = unit::ProjectOrDie(cameras[v], at);
    c.score = score;
  }

  /// This frame triangulated, then checked against the track; returns the wrist.
  Eigen::Vector3d Solve(const FrameDetections& frame, TriangulatedSkeleton* before = nullptr) const {
    const PersonTrack track = Track();
    const CandidateGraph graph(cameras, layout, frame);
    TriangulatedSkeleton s = TriangulateSkeleton(cameras, graph, choice, options.triangulation);
    if (before) *before = s;
    PreferTrackConsistentViews(cameras, graph, choice, order, layout.parents, track.Predict(options), track, options,
                               &s);
    EXPECT_TRUE(s.valid[kRWrist]);
    return s.position.col(kRWrist);
  }

  Eigen::Vector3d Wrist() const { return X.col(kRWrist); }
  Eigen::Vector3d Far() const { return Wrist() + Eigen::Vector3d(0.35, -0.2, 0.0); }
};

// Shelf frame 236 in miniature: the weak candidates of two views agree on a point 0.4 m
// away (another person's wrist), the strong candidate of a third view still sees the
// tracked wrist, the fourth sees none. The robust triangulation takes the agreeing pair.
TEST(UnitMotionCheck, TwoWeakViewsAgreeingFarLoseToOneStrongViewOfTheTrackedWrist) {
  Scene scene;
  FrameDetections frame = scene.Project(scene.X);
  scene.MoveWrist(&frame, 0, scene.Far(), 0.45);
  scene.MoveWrist(&frame, 1, scene.Far(), 0.3);
  scene.MoveWrist(&frame, 2, scene.Wrist(), 0.85);
  scene.choice[3][kRWrist] = -1;
  TriangulatedSkeleton before;
  const Eigen::Vector3d wrist = scene.Solve(frame, &before);
  ASSERT_LT((before.position.col(kRWrist) - scene.Far()).norm(), 0.02) << "the scene must mislead the triangulation";
  EXPECT_LT((wrist - scene.Wrist()).norm(), 0.01);
}

TEST(UnitMotionCheck, AFastMoveThatEveryViewSeesIsKept) {
  Scene scene;
  FrameDetections frame = scene.Project(scene.X);
  for (int v = 0; v < kViews; ++v) scene.MoveWrist(&frame, v, scene.Far(), 0.9);
  EXPECT_LT((scene.Solve(frame) - scene.Far()).norm(), 0.02);
}

TEST(UnitMotionCheck, StrongViewsAgreeingFarBeatAWeakViewOfTheTrack) {
  Scene scene;
  FrameDetections frame = scene.Project(scene.X);
  scene.MoveWrist(&frame, 0, scene.Far(), 0.9);
  scene.MoveWrist(&frame, 1, scene.Far(), 0.8);
  scene.MoveWrist(&frame, 2, scene.Wrist(), 0.5);
  scene.choice[3][kRWrist] = -1;
  EXPECT_LT((scene.Solve(frame) - scene.Far()).norm(), 0.02);
}

TEST(UnitMotionCheck, TwoViewsOfTheTrackOutweighOneWeakerPairAgreeingFar) {
  Scene scene;
  FrameDetections frame = scene.Project(scene.X);
  scene.MoveWrist(&frame, 0, scene.Far(), 0.5);
  scene.MoveWrist(&frame, 1, scene.Far(), 0.4);
  scene.MoveWrist(&frame, 2, scene.Wrist(), 0.5);
  scene.MoveWrist(&frame, 3, scene.Wrist(), 0.45);
  // The pairs tie on weight for the robust step (0.9 vs 0.95 is close): whichever it takes,
  // the track's two views carry more evidence than the far pair.
  EXPECT_LT((scene.Solve(frame) - scene.Wrist()).norm(), 0.02);
}

TEST(UnitMotionCheck, AnArmMovesWithItsBody) {
  Scene scene;
  // The whole person stepped 0.4 m this frame (a jump, or a missed frame), and a strong
  // candidate of one view is left where the wrist was (another person's hand there): the
  // wrist is expected where its elbow took it, so the two views that follow the body win.
  const Eigen::Matrix3Xd moved = scene.X.colwise() + (scene.Far() - scene.Wrist());
  FrameDetections frame = scene.Project(moved);
  scene.MoveWrist(&frame, 0, moved.col(kRWrist), 0.45);
  scene.MoveWrist(&frame, 1, moved.col(kRWrist), 0.3);
  scene.MoveWrist(&frame, 2, scene.Wrist(), 0.85);
  scene.choice[3][kRWrist] = -1;
  EXPECT_LT((scene.Solve(frame) - moved.col(kRWrist)).norm(), 0.02);
}

TEST(UnitExpectedJoints, AJointRidesWithItsParentOrMovesByItsOwnEstimate) {
  // A chain root -> a -> b -> c: the root moved 0.1 m in x from its prediction, b has its
  // own estimate 0.05 m in y off its prediction, a and c have none this frame.
  const std::vector<int> parents = {-1, 0, 1, 2};
  PersonPrediction prediction;
  prediction.joints = Eigen::Matrix3Xd::Zero(3, 4);
  prediction.known.assign(4, true);
  TriangulatedSkeleton observed = EmptyTriangulatedSkeleton(2, 4);
  observed.valid = {true, false, true, false};
  observed.position.col(0) = Eigen::Vector3d(0.1, 0, 0);
  observed.position.col(2) = Eigen::Vector3d(0, 0.05, 0);
  ExpectedJoints expected(prediction, parents);
  EXPECT_TRUE(expected.At(0).isZero()) << "a root has no parent to ride with";
  for (int j = 0; j < 4; ++j) expected.Settle(j, observed);
  EXPECT_TRUE(expected.At(1).isApprox(Eigen::Vector3d(0.1, 0, 0))) << "rides with the root";
  EXPECT_TRUE(expected.At(2).isApprox(Eigen::Vector3d(0.1, 0, 0))) << "its parent a rode with the root";
  EXPECT_TRUE(expected.At(3).isApprox(Eigen::Vector3d(0, 0.05, 0))) << "its parent b moved by its own estimate";
  // A joint the prediction does not know has no displacement of its own: it passes on its parent's.
  prediction.known[2] = false;
  ExpectedJoints unknown(prediction, parents);
  for (int j = 0; j < 4; ++j) unknown.Settle(j, observed);
  EXPECT_TRUE(unknown.At(3).isApprox(Eigen::Vector3d(0.1, 0, 0)));
}

}  // namespace
}  // namespace tcap
