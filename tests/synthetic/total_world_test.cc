#include "synthetic/total_world.h"

#include <gtest/gtest.h>

#include "common/body_model/builtin_model.h"
#include "synthetic/arm_ik.h"
#include "synthetic/hand_shapes.h"

namespace tcap {
namespace {

TotalWorldOptions Options(const std::string& scenario, int frames) {
  TotalWorldOptions o;
  o.scenario = scenario;
  o.frame_count = frames;
  return o;
}

TEST(TotalWorld, EveryScenarioStandsOnTheFloorWithDistinctPeople) {
  for (const std::string& name : TotalScenarioNames()) {
    const TotalWorld world(BuiltinBodyModel(), Options(name, 60));
    for (int t = 0; t < world.frame_count(); t += 10) {
      const std::vector<TotalTruth> truth = world.Truth(t);
      ASSERT_EQ(static_cast<int>(truth.size()), world.person_count());
      for (const TotalTruth& p : truth) {
        double lowest = 1e9, highest = -1e9;
        for (int j = 0; j < 25; ++j) lowest = std::min(lowest, p.body25(2, j)), highest = std::max(highest, p.body25(2, j));
        EXPECT_NEAR(lowest, 0.01, 0.02) << name << " frame " << t << " person " << p.id;
        EXPECT_GT(highest, 1.4) << name;  // eyes of an adult
        EXPECT_LT(highest, 2.0) << name;
      }
      for (size_t a = 0; a < truth.size(); ++a) {
        for (size_t b = a + 1; b < truth.size(); ++b) {
          // Apart enough not to be one body (the "hug" pair stands 0.4 m apart on purpose).
          EXPECT_GT((truth[a].body25.col(8) - truth[b].body25.col(8)).norm(), 0.35) << name << " pelvises of " << a << ", " << b;
        }
      }
    }
  }
}

TEST(TotalWorld, HandshakeBringsTheRightHandsTogetherAndClapTheHandsOfOnePerson) {
  const TotalWorld world(BuiltinBodyModel(), Options("interaction", 60));
  const std::vector<TotalTruth> truth = world.Truth(50);  // t = 2 s: mid-handshake, mid-clap cycle
  const double shake = (truth[0].right_hand.col(9) - truth[1].right_hand.col(9)).norm();
  EXPECT_LT(shake, 0.15);
  double closest = 1e9;
  for (int t = 25; t < 60; ++t) {
    const TotalTruth p = world.Truth(t)[2];
    closest = std::min(closest, (p.left_hand.col(9) - p.right_hand.col(9)).norm());
  }
  EXPECT_LT(closest, 0.12);  // the clapping hands meet
}

TEST(TotalWorld, EnterWalksInBesideThePartnerAndReachesToTheirFace) {
  const TotalWorld world(BuiltinBodyModel(), Options("enter", 110));
  EXPECT_EQ(world.person_count(), 3);
  const auto apart = [&](int t) {
    const std::vector<TotalTruth> truth = world.Truth(t);
    return (truth[0].body25.col(8) - truth[1].body25.col(8)).head<2>().norm();
  };
  EXPECT_GT(apart(0), 2.0);              // starts outside the group
  EXPECT_NEAR(apart(100), 0.45, 0.05);   // stands beside person 0
  const std::vector<TotalTruth> truth = world.Truth(105);  // t = 4.2 s: mid touch-face
  EXPECT_LT((truth[1].body25.col(4) - truth[0].body25.col(0)).norm(), 0.3) << "right wrist next to the partner's nose";
}

TEST(TotalWorld, PartObservationsAreScoredAndFramesAreReproducible) {
  const TotalWorld world(BuiltinBodyModel(), Options("gestures", 30));
  const TotalFrame a = world.Frame(20), b = world.Frame(20);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  int hands = 0, faces = 0;
  double zeta = 0;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    const PartObservation& p = a.parts[i];
    EXPECT_EQ(p.keypoints, b.parts[i].keypoints);
    EXPECT_GE(p.zeta, 0.0);
    EXPECT_LE(p.zeta, 1.0);
    EXPECT_GE(p.xi, 0.0);
    EXPECT_LE(p.xi, 1.0);
    EXPECT_EQ(p.keypoints.cols(), BodyPartKeypointCount(p.part));
    if (p.part == BodyPart::kFace) {
      ++faces;
    } else {
      ++hands;
      zeta += p.zeta;
      EXPECT_EQ(p.regressed_pose.size(), 45);
    }
  }
  // Two people, six views: most hands and the faces of the front views are found.
  EXPECT_GE(hands, 12);
  EXPECT_GE(faces, 4);
  EXPECT_GT(zeta / hands, 0.5);  // a regressor fed the right hand agrees with the detector
}

TEST(TotalWorld, RegressorFedTheWrongHandDisagreesWithTheKeypoints) {
  const BodyModel& model = BuiltinBodyModel();
  const TotalWorld world(model, Options("gestures", 30));
  const TotalFrame frame = world.Frame(20);
  double right_sum = 0, wrong_sum = 0;
  int n = 0;
  SyntheticRng rng(7);
  for (int v = 0; v < static_cast<int>(world.cameras().size()); ++v) {
    for (const PartInView& hand : frame.view_parts[v]) {
      if (hand.part == BodyPart::kFace || !hand.detectable) continue;
      const BodyPart other = hand.part == BodyPart::kLeftHand ? BodyPart::kRightHand : BodyPart::kLeftHand;
      const Eigen::Matrix3Xd keypoints = SimulatePartKeypoints(hand, hand.box, PartDetectorErrorModel{}, rng);
      const double diag = hand.box.Diagonal();
      for (const BodyPart side : {hand.part, other}) {
        const HandRegression r = SimulateHandRegression(hand, side, PartDetectorErrorModel{}, rng);
        const double zeta = CrossModalityScore(
            ProjectRegressedHand(model, world.cameras()[v], side == BodyPart::kLeftHand, r.pose, r.orientation, hand.world.col(0)),
            keypoints, diag);
        (side == hand.part ? right_sum : wrong_sum) += zeta;
      }
      ++n;
    }
  }
  ASSERT_GT(n, 4);
  EXPECT_GT(right_sum / n, wrong_sum / n + 0.2);
}

TEST(ArmIk, ReachesAPointInFrontOfTheChest) {
  const BodyModel& model = BuiltinBodyModel();
  BodyModelParams params;
  const Eigen::Vector3d shoulder = model.Pose(params, false).joints.col(smplx::kRightShoulder);
  const Eigen::Vector3d target = shoulder + Eigen::Vector3d(0.15, -0.15, 0.35);  // in front, inward, lower
  EXPECT_LT(ReachWithArm(model, false, target, &params), 1e-3);
  EXPECT_GE(params.pose(1, smplx::kRightElbow), 0.0);  // the right elbow bends forwards only
  EXPECT_GT(ReachWithArm(model, false, shoulder + Eigen::Vector3d(0, 0, 2.0), &params), 1.0);  // out of reach
}

TEST(HandShapes, MirroredPoseOfTheLeftHandIsTheRightHand) {
  for (const FingerFlexion& shape : {OpenHand(), Fist(), PointingHand(), CountingHand(3)}) {
    EXPECT_LT((MirrorHandPose(HandPose(shape, true)) - HandPose(shape, false)).norm(), 1e-12);
  }
  const BodyModel& model = BuiltinBodyModel();
  BodyModelParams params;
  params.SetJoints(smplx::kLeftHandFirstJoint, HandPose(Fist(), true));
  params.SetJoints(smplx::kRightHandFirstJoint, HandPose(Fist(), false));
  const Eigen::Matrix3Xd left = model.Points(params, model.keypoints().left_hand);
  const Eigen::Matrix3Xd right = model.Points(params, model.keypoints().right_hand);
  // A fist curls the fingertips down towards the palm (-y) and back towards the wrist.
  EXPECT_LT(left(1, 8), left(1, 5) - 0.01);
  EXPECT_LT((left.col(8) - left.col(0)).norm(), (left.col(5) - left.col(0)).norm() + 0.03);
  EXPECT_NEAR(left(1, 8), right(1, 8), 1e-3);  // symmetric
}

}  // namespace
}  // namespace tcap
