#include "fusion/export/person_animation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/body_model/builtin_model.h"
#include "fusion/export/humanoid_joints.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using testing_export::PosedJoint;
using testing_export::SyntheticRunOptions;
using testing_export::WriteSyntheticRun;
using testing_io::ScratchDir;

/// Person 0's animation of a synthetic run written with `options`, and the run.
struct Animated {
  AnimatedSkeleton animation;
  testing_export::SyntheticRun run;
};

Animated AnimatePersonZero(const ScratchDir& dir, const SyntheticRunOptions& options) {
  Animated out;
  out.run = WriteSyntheticRun(dir.Path("run"), options);
  const std::map<int, PersonTrack> tracks = ReadPersonTracks(dir.Path("run"));
  out.animation = AnimatePerson(BuiltinBodyModel(), tracks.at(0), options.fps);
  return out;
}

/// Largest distance over frames and exported joints between the animation and the posed truth.
double MaxJointError(const Animated& a, int first_frame = 0) {
  double worst = 0.0;
  for (int f = 0; f < a.animation.frame_count(); ++f)
    for (int j = 0; j < a.animation.joint_count(); ++j) {
      const Eigen::Vector3d truth = PosedJoint(a.run.params[0][first_frame + f], HumanoidJoints()[j].smplx_joint);
      worst = std::max(worst, (a.animation.Position(f, j) - truth).norm());
    }
  return worst;
}

TEST(PersonAnimation, EveryJointIsWhereTheFitPutsIt) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {});
  ASSERT_EQ(a.animation.frame_count(), 24);
  EXPECT_EQ(a.animation.joint_count(), 52);
  EXPECT_EQ(a.animation.CountFrames(PoseSource::kFit), 24);
  EXPECT_DOUBLE_EQ(a.animation.fps, 30.0);
  EXPECT_LT(MaxJointError(a), 1e-9);
  // The rotations are the model's own forward kinematics.
  const PosedBody posed = BuiltinBodyModel().Pose(a.run.params[0][10], false);
  const int wrist = HumanoidJointIndex("LeftHand");
  EXPECT_TRUE(a.animation.frames[10].world_from_joint[wrist].linear().isApprox(posed.rotations[smplx::kLeftWrist], 1e-12));
}

TEST(PersonAnimation, ChildrenSitAtTheirRestOffsetsFromTheirParents) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {.betas_drift = 0.3});
  for (int f : {0, 13, 23})
    for (int j = 1; j < a.animation.joint_count(); ++j) {
      const SkeletonPose& pose = a.animation.frames[f];
      const SkeletonJoint& joint = a.animation.joints[j];
      const Eigen::Vector3d expected = pose.world_from_joint[joint.parent] * joint.rest_offset;
      EXPECT_LT((pose.world_from_joint[j].translation() - expected).norm(), 1e-12) << joint.name;
    }
}

TEST(PersonAnimation, OneShapeForTheRunMovesJointsByMillimetresWhenTheFitsShapeDrifts) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {.betas_drift = 0.15});  // betas +-0.15: +-0.6 cm of stature
  const double error = MaxJointError(a);
  EXPECT_GT(error, 1e-4) << "the drift changes the fitted bones";
  EXPECT_LT(error, 0.01);
  for (int f = 0; f < a.animation.frame_count(); ++f)  // the root stays on each frame's own pelvis
    EXPECT_LT((a.animation.Position(f, 0) - PosedJoint(a.run.params[0][f], smplx::kPelvis)).norm(), 1e-9);
}

TEST(PersonAnimation, FramesWithoutAFitAreFittedToTheirSkeleton) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {.frames_without_fit = {8, 9, 10}});
  EXPECT_EQ(a.animation.CountFrames(PoseSource::kSkeleton), 3);
  EXPECT_EQ(a.animation.frames[9].source, PoseSource::kSkeleton);
  const int wrist = HumanoidJointIndex("RightHand");
  for (int f : {8, 9, 10}) {
    const Eigen::Vector3d truth = PosedJoint(a.run.params[0][f], smplx::kRightWrist);
    EXPECT_LT((a.animation.Position(f, wrist) - truth).norm(), 0.03) << "frame " << f;
  }
}

TEST(PersonAnimation, AbsentFramesHoldTheLastPoseAndTheFileSpansFirstToLastAppearance) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {.frames_absent = {0, 1, 11, 12, 23}});
  EXPECT_EQ(a.animation.first_frame, 2);
  ASSERT_EQ(a.animation.frame_count(), 21);  // frames 2..22
  EXPECT_EQ(a.animation.CountFrames(PoseSource::kHeld), 2);
  for (int held : {11, 12}) {
    const SkeletonPose& pose = a.animation.frames[held - 2];
    EXPECT_EQ(pose.source, PoseSource::kHeld);
    for (int j = 0; j < a.animation.joint_count(); ++j)
      EXPECT_TRUE(pose.world_from_joint[j].isApprox(a.animation.frames[10 - 2].world_from_joint[j])) << j;
  }
  EXPECT_LT((a.animation.Position(13 - 2, 0) - PosedJoint(a.run.params[0][13], smplx::kPelvis)).norm(), 1e-9);
}

TEST(PersonAnimation, EndSitesAreTheFingertipsAndToes) {
  ScratchDir dir;
  const Animated a = AnimatePersonZero(dir, {});
  const SkeletonJoint& index3 = a.animation.joints[HumanoidJointIndex("LeftHandIndex3")];
  EXPECT_GT(index3.end_site.x(), 0.005) << "the left hand's fingertips point along +x at rest";
  EXPECT_LT(index3.end_site.norm(), 0.05);
  const SkeletonJoint& toe = a.animation.joints[HumanoidJointIndex("RightToeBase")];
  EXPECT_GT(toe.end_site.z(), 0.0) << "toes point forward (+z) at rest";
  EXPECT_TRUE(a.animation.joints[HumanoidJointIndex("Spine")].end_site.isZero()) << "only leaves have end sites";
}

TEST(PersonAnimation, ATrackWithNothingToPoseIsAnError) {
  PersonTrack track;
  track.id = 4;
  PersonFrame frame;
  frame.skeleton = Skeleton3D{4, Eigen::Matrix4Xd::Ones(4, 17)};  // COCO-17: no fit from it
  track.frames.push_back(frame);
  EXPECT_THAT([&] { AnimatePerson(BuiltinBodyModel(), track, 30.0); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("person 4: no fitted body")));
  EXPECT_THROW(AnimatePerson(BuiltinBodyModel(), track, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tcap::exporter
