#include "edge/bootstrap/part_bootstrapper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/body_model/builtin_model.h"
#include "synthetic/total_world.h"
#include "common/skeleton/body25.h"
#include "synthetic/synthetic_part_backends.h"

namespace tcap {
namespace {

// People of a synthetic frame as an edge would get them from fusion: true skeletons and
// the true 2D wrists and noses as their associated detections.
std::vector<PersonInView> PeopleInView(const TotalFrame& frame, const Camera& camera) {
  std::vector<PersonInView> people;
  for (const TotalTruth& t : frame.truth) {
    PersonInView p;
    p.id = 10 + t.id;
    p.joints = Eigen::Matrix4Xd::Ones(4, 25);
    p.joints.topRows<3>() = t.body25;
    p.associated = Eigen::Matrix3Xd::Zero(3, 25);
    for (int j = 0; j < 25; ++j) {
      Eigen::Vector2d pixel;
      if (camera.Project(t.body25.col(j), &pixel) && camera.InImage(pixel)) p.associated.col(j) << pixel, 0.8;
    }
    people.push_back(p);
  }
  return people;
}

struct Score {
  int retained = 0, correct = 0;
};

Score RunScene(BootstrapMode mode) {
  TotalWorldOptions o;
  o.scenario = "handshake";
  o.frame_count = 40;
  const TotalWorld world(BuiltinBodyModel(), o);
  BootstrapOptions options;
  options.mode = mode;
  const PartBootstrapper bootstrapper(BuiltinBodyModel(), options);
  SyntheticPartBackends backends;
  Score score;
  for (int t = 20; t < 40; t += 4) {
    const TotalFrame frame = world.Frame(t);
    for (int v = 0; v < static_cast<int>(world.cameras().size()); ++v) {
      backends.scene.SetView(t, v, &frame.view_parts[v]);
      BootstrapStats stats;
      const auto observations = bootstrapper.Run(world.cameras()[v], ViewFrame{t, v, nullptr},
                                                 PeopleInView(frame, world.cameras()[v]), backends.Backends(), &stats);
      EXPECT_EQ(stats.kept, static_cast<int>(observations.size()));
      EXPECT_GE(stats.total_ms, stats.backend_ms);
      for (const PartObservation& obs : observations) {
        EXPECT_EQ(obs.view, v);
        EXPECT_EQ(obs.keypoints.cols(), BodyPartKeypointCount(obs.part));
        if (obs.part == BodyPart::kFace) continue;
        EXPECT_EQ(obs.regressed_pose.size(), 45);
        const int dominant = backends.scene.Dominant(obs.box, false);
        ++score.retained;
        score.correct += dominant >= 0 && frame.view_parts[v][dominant].person + 10 == obs.person_id &&
                         frame.view_parts[v][dominant].part == obs.part;
      }
    }
  }
  return score;
}

TEST(PartBootstrapper, DoubleCheckNmsGivesShakingHandsToTheirOwners) {
  const Score nms = RunScene(BootstrapMode::kDoubleCheck);
  const Score baseline = RunScene(BootstrapMode::kPerWristBaseline);
  ASSERT_GT(nms.retained, 20);
  ASSERT_GT(baseline.retained, 20);
  const double nms_accuracy = double(nms.correct) / nms.retained;
  const double baseline_accuracy = double(baseline.correct) / baseline.retained;
  EXPECT_GT(nms_accuracy, 0.9);
  EXPECT_GT(nms_accuracy, baseline_accuracy + 0.15);
}

// A hand detector that finds nothing, and a keypoint detector that notes the boxes it gets.
struct FindsNothing : HandDetector {
  std::vector<DetectedBox> Detect(const ViewFrame&, const PixelBox&) override { return {}; }
};
struct NotesBoxes : HandKeypointDetector {
  explicit NotesBoxes(HandKeypointDetector& inner) : inner(&inner) {}
  Eigen::Matrix3Xd Detect(const ViewFrame& frame, const PixelBox& crop) override { return inner->Detect(frame, crop); }
  Eigen::Matrix3Xd DetectInBox(const ViewFrame& frame, const DetectedBox& box) override {
    boxes.push_back(box);
    return Detect(frame, box.box);
  }
  HandKeypointDetector* inner;
  std::vector<DetectedBox> boxes;
};

TEST(PartBootstrapper, TheRoiAsAHandBoxIsTurnedAlongTheForearm) {
  TotalWorldOptions o;
  o.scenario = "handshake";
  o.frame_count = 24;
  const TotalWorld world(BuiltinBodyModel(), o);
  const TotalFrame frame = world.Frame(20);
  const Camera& camera = world.cameras()[0];
  SyntheticPartBackends synthetic;
  synthetic.scene.SetView(20, 0, &frame.view_parts[0]);
  FindsNothing nothing;
  NotesBoxes noted(synthetic.keypoints);
  PartBackends backends = synthetic.Backends();
  backends.hands = &nothing;
  backends.hand_keypoints = &noted;
  const std::vector<PersonInView> people = PeopleInView(frame, camera);
  const PartBootstrapper bootstrapper(BuiltinBodyModel(), BootstrapOptions{});
  bootstrapper.Run(camera, ViewFrame{20, 0, nullptr}, people, backends);
  ASSERT_GE(noted.boxes.size(), 2u) << "the fallback: every hand RoI itself";
  for (const DetectedBox& box : noted.boxes) {
    ASSERT_TRUE(box.angle.has_value());
    // The forearm of the hand whose RoI this is: elbow -> wrist in the image, the one
    // whose projected wrist is nearest the box centre.
    const Eigen::Vector2d centre(box.box.x + box.box.width / 2, box.box.y + box.box.height / 2);
    double best = 1e300, expected = 0;
    for (const PersonInView& p : people) {
      for (const auto& [elbow, wrist] : {std::pair{body25::kLElbow, body25::kLWrist}, std::pair{body25::kRElbow, body25::kRWrist}}) {
        Eigen::Vector2d e, w;
        if (!camera.Project(p.joints.col(elbow).head<3>(), &e) || !camera.Project(p.joints.col(wrist).head<3>(), &w)) continue;
        if ((w - centre).norm() < best) best = (w - centre).norm(), expected = *AngleToUpright(w - e);
      }
    }
    EXPECT_NEAR(std::remainder(*box.angle - expected, 2 * M_PI), 0, 0.05) << "box at " << centre.transpose();
  }
}

TEST(PartBootstrapper, RequiresEveryBackend) {
  const PartBootstrapper bootstrapper(BuiltinBodyModel());
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = K(1, 1) = 500;
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  EXPECT_THROW(bootstrapper.Run(Camera("c", K, pose, 100, 100), ViewFrame{}, {}, PartBackends{}), std::invalid_argument);
}

TEST(PredictPeople, MovesJointsByTheirLastVelocity) {
  PersonInView a, b;
  a.id = b.id = 1;
  a.joints = Eigen::Matrix4Xd::Ones(4, 25);
  b.joints = a.joints;
  b.joints.row(0).array() += 0.1;  // moved 0.1 m in x from `a` to `b`
  const std::vector<PersonInView> next = PredictPeople({b}, {a});
  ASSERT_EQ(next.size(), 1u);
  EXPECT_NEAR(next[0].joints(0, 3), 1.2, 1e-12);
  EXPECT_NEAR(next[0].joints(1, 3), 1.0, 1e-12);
  EXPECT_NEAR(PredictPeople({b}, {})[0].joints(0, 3), 1.1, 1e-12);  // no history: stays
}

}  // namespace
}  // namespace tcap
