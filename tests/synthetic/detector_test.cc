// Tests of the synthetic detector's error model, on hand-placed people and on the world.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/skeleton/layout.h"
#include "synthetic/body.h"
#include "synthetic/detector.h"
#include "synthetic/rig.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

int J(const char* name) { return Body25Layout().JointIndex(name); }

DetectorErrorModel Perfect() {
  DetectorErrorModel m;
  m.pixel_noise_sigma = 0;
  m.miss_rate = 0;
  m.false_positive_rate = 0;
  m.occlusion_miss_rate = 0;
  return m;
}

Eigen::Matrix3Xd PersonAt(double x, double y, double heading = 0.0) {
  BodyState s;
  s.position = Eigen::Vector2d(x, y);
  s.heading = heading;
  return PoseBody25(1.75, s);
}

// One camera at (4, 0, 2.5) looking at the origin.
std::vector<Camera> OneCamera() {
  CircularRigOptions o;
  o.camera_count = 1;
  return MakeCircularRig(o);
}

TEST(SyntheticDetector, PerfectDetectorReturnsExactProjections) {
  const std::vector<Camera> cams = OneCamera();
  const std::vector<Eigen::Matrix3Xd> people = {PersonAt(0, -0.8), PersonAt(0, 0.8, 1.0)};
  const LabelledDetections d = SimulateDetections(cams, Body25Layout(), people, Perfect(), 7);
  ASSERT_EQ(d.detections.size(), 1u);
  for (int j = 0; j < 25; ++j) {
    ASSERT_EQ(d.detections[0].candidates[j].size(), 2u);
    for (size_t c = 0; c < 2; ++c) {
      const int p = d.owner[0][j][c];
      ASSERT_GE(p, 0);
      Eigen::Vector2d px;
      ASSERT_TRUE(cams[0].Project(people[p].col(j), &px));
      EXPECT_LT((d.detections[0].candidates[j][c].pixel - px).norm(), 1e-9);
    }
  }
  // PAFs: same person strong, the two people (far apart in the image) unlinked.
  for (int k = 0; k < Body25Layout().limb_count(); ++k) {
    const auto [A, B] = Body25Layout().limbs[k];
    const Eigen::MatrixXd& paf = d.detections[0].pafs[k];
    ASSERT_EQ(paf.rows(), 2);
    ASSERT_EQ(paf.cols(), 2);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        if (d.owner[0][A][a] == d.owner[0][B][b]) {
          EXPECT_GE(paf(a, b), 0.6);
          EXPECT_LE(paf(a, b), 0.95);
        } else {
          EXPECT_EQ(paf(a, b), 0.0);
        }
      }
  }
}

TEST(SyntheticDetector, NearbyPeopleLeakPafsAcrossEachOther) {
  const std::vector<Camera> cams = OneCamera();
  // Side by side, 15 cm apart across the view: corresponding joints ~35 px apart.
  const std::vector<Eigen::Matrix3Xd> people = {PersonAt(0, 0), PersonAt(0, 0.15)};
  const LabelledDetections d = SimulateDetections(cams, Body25Layout(), people, Perfect(), 3);
  int confused = 0;
  for (int k = 0; k < Body25Layout().limb_count(); ++k) {
    const auto [A, B] = Body25Layout().limbs[k];
    const Eigen::MatrixXd& paf = d.detections[0].pafs[k];
    for (int a = 0; a < paf.rows(); ++a)
      for (int b = 0; b < paf.cols(); ++b)
        if (d.owner[0][A][a] != d.owner[0][B][b]) {
          EXPECT_GE(paf(a, b), 0.3);
          EXPECT_LE(paf(a, b), 0.7);
          ++confused;
        }
  }
  EXPECT_GT(confused, 20);
}

TEST(SyntheticDetector, NearerPersonOccludesTheOneBehind) {
  const std::vector<Camera> cams = OneCamera();
  // The camera is at +x: person 0 at x = 1 stands in front of person 1 at x = -1.
  const std::vector<Eigen::Matrix3Xd> people = {PersonAt(1, 0), PersonAt(-1, 0)};
  DetectorErrorModel m = Perfect();
  m.occlusion_miss_rate = 1.0;
  const LabelledDetections d = SimulateDetections(cams, Body25Layout(), people, m, 5);
  auto seen = [&](int person, const char* joint) {
    const std::vector<int>& owners = d.owner[0][J(joint)];
    return std::count(owners.begin(), owners.end(), person) == 1;
  };
  for (int j = 0; j < 25; ++j) EXPECT_TRUE(seen(0, Body25Layout().joint_names[j].c_str()));
  // The camera looks down from 2.5 m: the back person's legs fall behind the front
  // person's trunk, while its head and shoulders rise above the front person's head.
  for (const char* hidden : {"MidHip", "RKnee", "LKnee", "RAnkle", "LAnkle", "LBigToe", "RHeel"})
    EXPECT_FALSE(seen(1, hidden)) << hidden;
  for (const char* visible : {"Nose", "REye", "LEar", "RShoulder", "LShoulder"})
    EXPECT_TRUE(seen(1, visible)) << visible;
}

TEST(SyntheticDetector, AHiddenLimbIsContinuedOntoTheJointInFrontWhenTheModelSaysSo) {
  const std::vector<Camera> cams = OneCamera();
  // Person 1 stands 0.4 m behind person 0 (the camera is at +x): parts of 1 hide behind 0.
  const std::vector<Eigen::Matrix3Xd> people = {PersonAt(1, 0), PersonAt(0.6, 0.1)};
  DetectorErrorModel m = Perfect();
  m.occlusion_miss_rate = 1.0;
  m.paf_confusion_distance_px = 80;
  // PAFs from person 1's seen joint A to person 0's joint B, where 1's own B is hidden and
  // 0's B is within the confusion distance of it, over several seeds: the takeover entries.
  const auto takeover_pafs = [&](double rate) {
    m.hidden_limb_takeover_rate = rate;
    std::vector<double> values;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const LabelledDetections d = SimulateDetections(cams, Body25Layout(), people, m, seed);
      for (int k = 0; k < Body25Layout().limb_count(); ++k) {
        const auto [A, B] = Body25Layout().limbs[k];
        const std::vector<int>& owners_b = d.owner[0][B];
        if (std::count(owners_b.begin(), owners_b.end(), 1) > 0) continue;  // 1's B is seen
        Eigen::Vector2d hidden, front;
        if (!cams[0].Project(people[1].col(B), &hidden) || !cams[0].Project(people[0].col(B), &front)) continue;
        if ((hidden - front).norm() >= m.paf_confusion_distance_px) continue;
        for (size_t a = 0; a < d.owner[0][A].size(); ++a)
          for (size_t b = 0; b < owners_b.size(); ++b)
            if (d.owner[0][A][a] == 1 && owners_b[b] == 0) values.push_back(d.detections[0].pafs[k](a, b));
      }
    }
    return values;
  };
  const std::vector<double> taken = takeover_pafs(1.0), confused = takeover_pafs(0.0);
  ASSERT_GE(taken.size(), 5u);
  ASSERT_EQ(taken.size(), confused.size());  // the same limbs: only the PAF draw differs
  for (double v : taken) {  // a real limb's range
    EXPECT_GE(v, 0.6);
    EXPECT_LE(v, 0.95);
  }
  for (double v : confused) {  // without takeover, the confusion range of close people
    EXPECT_GE(v, 0.3);
    EXPECT_LE(v, 0.7);
  }
}

TEST(SyntheticDetector, LeftRightFlipSwapsSides) {
  const std::vector<Camera> cams = OneCamera();
  const std::vector<Eigen::Matrix3Xd> people = {PersonAt(0, 0, 0.5)};
  DetectorErrorModel m = Perfect();
  m.left_right_flip_rate = 1.0;
  const LabelledDetections d = SimulateDetections(cams, Body25Layout(), people, m, 5);
  Eigen::Vector2d left_wrist, nose;
  ASSERT_TRUE(cams[0].Project(people[0].col(J("LWrist")), &left_wrist));
  ASSERT_TRUE(cams[0].Project(people[0].col(J("Nose")), &nose));
  ASSERT_EQ(d.detections[0].candidates[J("RWrist")].size(), 1u);
  EXPECT_LT((d.detections[0].candidates[J("RWrist")][0].pixel - left_wrist).norm(), 1e-9);
  EXPECT_LT((d.detections[0].candidates[J("Nose")][0].pixel - nose).norm(), 1e-9);
}

TEST(SyntheticDetector, FalsePositivesAndScoresFollowTheModel) {
  SyntheticWorldOptions o;
  o.false_positive_rate = 0.5;
  o.frame_count = 40;
  const SyntheticWorld world(o);
  long false_positives = 0, slots = 0;
  for (const SyntheticFrame& f : world.Generate()) {
    for (size_t v = 0; v < f.detections.size(); ++v)
      for (int j = 0; j < 25; ++j) {
        ++slots;
        const auto& cands = f.detections[v].candidates[j];
        for (size_t c = 0; c < cands.size(); ++c) {
          const bool fp = f.candidate_person[v][j][c] < 0;
          false_positives += fp;
          EXPECT_GE(cands[c].score, fp ? 0.15 : 0.5);
          EXPECT_LE(cands[c].score, fp ? 0.5 : 0.95);
          EXPECT_TRUE(world.cameras()[v].InImage(cands[c].pixel));
        }
      }
  }
  EXPECT_NEAR(static_cast<double>(false_positives) / slots, 0.5, 0.05);
}

TEST(SyntheticDetector, MissRateIsHonoured) {
  SyntheticWorldOptions o;
  o.miss_rate = 0.2;
  o.occlusion_miss_rate = 0.0;  // only the random misses
  o.false_positive_rate = 0.0;
  const SyntheticWorld world(o);
  long visible = 0, detected = 0;
  for (const SyntheticFrame& f : world.Generate()) {
    for (size_t v = 0; v < world.cameras().size(); ++v) {
      for (const Skeleton3D& s : f.truth)
        for (int j = 0; j < 25; ++j) {
          Eigen::Vector2d px;
          visible += world.cameras()[v].Project(s.joints.col(j).head<3>(), &px) && world.cameras()[v].InImage(px);
        }
      for (const auto& cands : f.detections[v].candidates) detected += static_cast<long>(cands.size());
    }
  }
  ASSERT_GT(visible, 10000);
  EXPECT_NEAR(1.0 - static_cast<double>(detected) / visible, 0.2, 0.05);
}

TEST(SyntheticDetector, OcclusionAddsMissesInTheWorld) {
  SyntheticWorldOptions o;
  o.miss_rate = 0.0;
  o.false_positive_rate = 0.0;
  o.occlusion_miss_rate = 1.0;
  const SyntheticWorld occluding(o);
  o.occlusion_miss_rate = 0.0;
  const SyntheticWorld clear(o);
  long with = 0, without = 0;
  for (int t = 0; t < o.frame_count; ++t) {
    for (const auto& view : occluding.Frame(t).detections)
      for (const auto& c : view.candidates) with += static_cast<long>(c.size());
    for (const auto& view : clear.Frame(t).detections)
      for (const auto& c : view.candidates) without += static_cast<long>(c.size());
  }
  EXPECT_LT(with, without);
  EXPECT_GT(with, without * 0.8);  // occlusion is local, not wholesale
}

TEST(SyntheticDetector, RejectsBadInput) {
  const std::vector<Camera> cams = OneCamera();
  DetectorErrorModel m;
  m.miss_rate = -0.1;
  EXPECT_THROW(SimulateDetections(cams, Body25Layout(), {PersonAt(0, 0)}, m, 1), std::invalid_argument);
  m = DetectorErrorModel{};
  m.hidden_limb_takeover_rate = 1.5;
  EXPECT_THROW(SimulateDetections(cams, Body25Layout(), {PersonAt(0, 0)}, m, 1), std::invalid_argument);
  EXPECT_THROW(SimulateDetections(cams, Body25Layout(), {Eigen::Matrix3Xd::Zero(3, 17)}, DetectorErrorModel{}, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace tcap
