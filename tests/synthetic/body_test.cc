// Tests of the procedural body, the floor paths and the circular rig of the synthetic world.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/skeleton/layout.h"
#include "synthetic/body.h"
#include "synthetic/motion.h"
#include "synthetic/rig.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

using P = BodyProportions;

int J(const char* name) { return Body25Layout().JointIndex(name); }

double Bone(const Eigen::Matrix3Xd& joints, const char* a, const char* b) {
  return (joints.col(J(a)) - joints.col(J(b))).norm();
}

TEST(SyntheticBody, StandingPoseHasAnthropometricHeights) {
  const double H = 1.8;
  BodyState standing;
  const Eigen::Matrix3Xd j = PoseBody25(H, standing);
  ASSERT_EQ(j.cols(), 25);
  EXPECT_NEAR(j(2, J("RShoulder")), 0.818 * H, 1e-9);
  EXPECT_NEAR(j(2, J("LShoulder")), 0.818 * H, 1e-9);
  EXPECT_NEAR(j(2, J("MidHip")), 0.530 * H, 1e-9);
  EXPECT_NEAR(j(2, J("RHip")), 0.530 * H, 1e-9);
  EXPECT_NEAR(j(2, J("RKnee")), 0.285 * H, 1e-9);
  EXPECT_NEAR(j(2, J("LAnkle")), 0.039 * H, 1e-9);
  EXPECT_NEAR(j(2, J("REye")), 0.936 * H, 1e-9);
  EXPECT_NEAR((j.col(J("RShoulder")) - j.col(J("LShoulder"))).norm(), 0.259 * H, 1e-9);
  EXPECT_NEAR(Bone(j, "RShoulder", "RElbow"), 0.186 * H, 1e-9);
  EXPECT_NEAR(Bone(j, "LElbow", "LWrist"), 0.146 * H, 1e-9);
  EXPECT_NEAR(Bone(j, "RHip", "RKnee"), 0.245 * H, 1e-9);
  EXPECT_NEAR(Bone(j, "LKnee", "LAnkle"), 0.246 * H, 1e-9);
  // Feet on the floor, head on top.
  EXPECT_NEAR(j(2, J("RHeel")), P::kSoleClearance * H, 1e-9);
  EXPECT_GT(j.row(2).minCoeff(), 0.0);
  EXPECT_LT(j.row(2).maxCoeff(), H);
}

TEST(SyntheticBody, HeadAndFeetFaceTheHeading) {
  BodyState s;
  s.heading = 2.0;
  s.position = Eigen::Vector2d(0.5, -0.3);
  s.gait_amplitude = 0.8;
  s.gait_phase = 1.0;
  const Eigen::Matrix3Xd j = PoseBody25(1.7, s);
  const Eigen::Vector3d forward(std::cos(s.heading), std::sin(s.heading), 0);
  const Eigen::Vector3d left(-std::sin(s.heading), std::cos(s.heading), 0);
  EXPECT_GT((j.col(J("Nose")) - j.col(J("Neck"))).dot(forward), 0.05);
  EXPECT_GT((j.col(J("Nose")) - j.col(J("REar"))).dot(forward), 0.05);
  EXPECT_GT((j.col(J("LEye")) - j.col(J("REye"))).dot(left), 0.03);
  EXPECT_GT((j.col(J("LEar")) - j.col(J("REar"))).dot(left), 0.1);
  EXPECT_GT((j.col(J("LHip")) - j.col(J("RHip"))).dot(left), 0.1);
  EXPECT_GT(j(2, J("REye")), j(2, J("Nose")));
  for (const char* side : {"L", "R"}) {
    const std::string s_(side);
    const Eigen::Vector3d toe = j.col(J((s_ + "BigToe").c_str())), heel = j.col(J((s_ + "Heel").c_str()));
    EXPECT_GT((toe - heel).dot(forward), 0.15) << side;
  }
  EXPECT_NEAR(j.row(0).mean(), 0.5, 0.3);  // the body stands where it was placed
  EXPECT_NEAR(j.row(1).mean(), -0.3, 0.3);
}

TEST(SyntheticBody, BoneLengthsDoNotDependOnPoseOrReach) {
  const double H = 1.65;
  const Eigen::Matrix3Xd rest = PoseBody25(H, BodyState{});
  const SkeletonLayout& layout = Body25Layout();
  ReachTarget reach{Eigen::Vector3d(0.4, -0.3, 1.0), 0.0};
  for (int i = 0; i < 40; ++i) {
    BodyState s;
    s.gait_phase = 0.37 * i;
    s.gait_amplitude = 0.03 * i;
    s.heading = -0.5 * i;
    s.head_yaw = 0.2 * std::sin(i);
    reach.weight = (i % 5) / 4.0;
    reach.point = Eigen::Vector3d(std::cos(s.heading), std::sin(s.heading), 0) * 0.5 + Eigen::Vector3d(0, 0, 1.0);
    const Eigen::Matrix3Xd j = PoseBody25(H, s, &reach);
    for (int k = 0; k < layout.joint_count(); ++k) {
      const int parent = layout.parents[k];
      if (parent < 0) continue;
      EXPECT_NEAR((j.col(k) - j.col(parent)).norm(), (rest.col(k) - rest.col(parent)).norm(), 1e-9)
          << layout.joint_names[k];
    }
    EXPECT_GT(j.row(2).minCoeff(), 0.0);
  }
}

TEST(SyntheticBody, ReachPutsTheRightWristOnAReachableTarget) {
  BodyState s;
  const Eigen::Matrix3Xd free = PoseBody25(1.75, s);
  ReachTarget reach{free.col(J("RShoulder")) + Eigen::Vector3d(0.35, -0.05, -0.3), 1.0};
  const Eigen::Matrix3Xd j = PoseBody25(1.75, s, &reach);
  EXPECT_LT((j.col(J("RWrist")) - reach.point).norm(), 1e-6);
  EXPECT_LT(j(2, J("RElbow")), j(2, J("RShoulder")));  // the elbow bends downwards
  EXPECT_TRUE(j.col(J("LWrist")).isApprox(free.col(J("LWrist"))));  // the other arm is untouched
}

TEST(SyntheticBody, GaitSwingsLegsAndArmsOutOfPhase) {
  // Forward offsets of right minus left ankle and wrist over one gait cycle: the legs
  // alternate and each arm swings against the leg of its side.
  double corr = 0, leg_min = 1, leg_max = -1;
  for (int i = 0; i < 36; ++i) {
    BodyState s;
    s.gait_amplitude = 1.0;
    s.gait_phase = i * 2 * M_PI / 36;
    const Eigen::Matrix3Xd j = PoseBody25(1.75, s);
    const double legs = j(0, J("RAnkle")) - j(0, J("LAnkle"));
    const double arms = j(0, J("RWrist")) - j(0, J("LWrist"));
    corr += legs * arms;
    leg_min = std::min(leg_min, legs);
    leg_max = std::max(leg_max, legs);
  }
  EXPECT_LT(corr, 0.0);
  EXPECT_LT(leg_min, -0.4);
  EXPECT_GT(leg_max, 0.4);
}

TEST(SyntheticPath, InterpolatesWaypointsPeriodically) {
  FloorPath path({{0.0, {0, 0}}, {1.0, {1, 0}}, {2.0, {1, 0}}}, 3.0, 0.0);
  EXPECT_TRUE(path.Linear(0.5).isApprox(Eigen::Vector2d(0.5, 0)));
  EXPECT_TRUE(path.Linear(1.5).isApprox(Eigen::Vector2d(1, 0)));  // standing
  EXPECT_TRUE(path.Linear(2.5).isApprox(Eigen::Vector2d(0.5, 0)));  // wrapping back
  EXPECT_TRUE(path.Linear(3.5).isApprox(path.Linear(0.5)));
  EXPECT_TRUE(path.Linear(-2.5).isApprox(path.Linear(0.5)));
  EXPECT_THROW(FloorPath({}, 1.0), std::invalid_argument);
  EXPECT_THROW(FloorPath({{0.5, {0, 0}}, {0.5, {1, 0}}}, 1.0), std::invalid_argument);
  EXPECT_THROW(FloorPath({{0.0, {0, 0}}, {1.5, {1, 0}}}, 1.0), std::invalid_argument);
}

TEST(SyntheticPath, SmoothingRoundsCornersButKeepsStraightRuns) {
  FloorPath path({{0.0, {0, 0}}, {2.0, {2, 0}}, {4.0, {2, 2}}}, 8.0, 0.3);
  EXPECT_TRUE(path.Position(1.0).isApprox(Eigen::Vector2d(1, 0), 1e-12));
  EXPECT_NEAR(path.Velocity(1.0).x(), 1.0, 1e-9);
  // At the corner the smoothed path cuts inside and keeps moving.
  const Eigen::Vector2d corner = path.Position(2.0);
  EXPECT_LT(corner.x(), 2.0);
  EXPECT_GT(corner.y(), 0.0);
  EXPECT_GT(path.Velocity(2.0).norm(), 0.5);
}

TEST(SyntheticPath, WalkerTurnsTowardsItsDirectionAndStepsWithDistance) {
  FloorPath path({{0.0, {0, 0}}, {2.0, {0, 2}}, {3.0, {0, 2}}}, 6.0);
  WalkStyle style;
  const std::vector<BodyState> s = IntegrateWalk(path, style, 150, 25.0);
  ASSERT_EQ(s.size(), 150u);
  EXPECT_NEAR(s[25].heading, M_PI / 2, 0.05);  // walking along +y
  EXPECT_GT(s[25].gait_amplitude, 0.5);
  EXPECT_LT(s[62].gait_amplitude, 0.05);  // standing at (0, 2)
  EXPECT_NEAR(s[62].gait_phase, s[66].gait_phase, 1e-6);
  EXPECT_NEAR(std::abs(s[110].heading), M_PI / 2, 0.05);  // walking back along -y
  EXPECT_LT(s[110].heading, 0.0);
}

TEST(SyntheticRig, CamerasSitOnTheCircleAndLookAtTheCentre) {
  CircularRigOptions o;
  o.camera_count = 7;
  const std::vector<Camera> rig = MakeCircularRig(o);
  ASSERT_EQ(rig.size(), 7u);
  for (size_t i = 0; i < rig.size(); ++i) {
    EXPECT_EQ(rig[i].name(), std::to_string(i));
    EXPECT_NEAR(rig[i].center().head<2>().norm(), 4.0, 1e-9);
    EXPECT_NEAR(rig[i].center().z(), 2.5, 1e-9);
    Eigen::Vector2d px;
    ASSERT_TRUE(rig[i].Project(o.look_at, &px));
    EXPECT_NEAR(px.x(), rig[i].K()(0, 2), 1e-6);
    EXPECT_NEAR(px.y(), rig[i].K()(1, 2), 1e-6);
    // Image y points down: a point above the target projects higher in the image.
    ASSERT_TRUE(rig[i].Project(o.look_at + Eigen::Vector3d(0, 0, 0.5), &px));
    EXPECT_LT(px.y(), rig[i].K()(1, 2));
  }
}

TEST(SyntheticRig, OptionalDistortionIsApplied) {
  CircularRigOptions o;
  o.k1 = -0.05;
  const std::vector<Camera> rig = MakeCircularRig(o);
  ASSERT_EQ(rig[0].distortion().size(), 4u);
  EXPECT_DOUBLE_EQ(rig[0].distortion()[0], -0.05);
}

}  // namespace
}  // namespace tcap
