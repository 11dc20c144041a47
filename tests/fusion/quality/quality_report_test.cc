// Per-person figures of the quality report against known answers: bone-length CV, left/right
// asymmetry, jitter from a known acceleration, the track timeline and the part rates.
#include "fusion/quality/quality_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/skeleton/body25.h"
#include "fusion/quality/bone_statistics.h"
#include "fusion/quality/sample_statistics.h"
#include "tests/fusion/quality/quality_test_util.h"

namespace tcap::quality {
namespace {

using testing::Rig3;
using testing::StandingPerson;

QualityInputs EmptyRun(int frames) {
  QualityInputs in;
  in.cameras = Rig3();
  in.layout = Body25Layout();
  for (int f = 0; f < frames; ++f) in.frames.push_back({f, {}, {}, {}});
  return in;
}

/// `person` scaled about its MidHip by `s`: every bone becomes s times as long.
Skeleton3D Scaled(Skeleton3D person, double s) {
  const Eigen::Vector3d hip = person.joints.col(body25::kMidHip).head<3>();
  for (int j = 0; j < person.joints.cols(); ++j)
    person.joints.col(j).head<3>() = hip + s * (person.joints.col(j).head<3>() - hip);
  return person;
}

const TrackReport& Track(const QualityReport& r, int id) {
  for (const TrackReport& t : r.people)
    if (t.id == id) return t;
  throw std::runtime_error("no track " + std::to_string(id));
}

TEST(QualityBones, CvOfBonesScalingByPlusMinusAIsA) {
  QualityInputs in = EmptyRun(20);
  const double a = 0.03;
  for (int f = 0; f < 20; ++f) in.frames[f].people = {Scaled(StandingPerson(4), f % 2 ? 1 + a : 1 - a)};
  const QualityReport r = ComputeQualityReport(in);
  const TrackReport& t = Track(r, 4);
  ASSERT_EQ(t.bones.size(), 24u);  // one per non-root BODY_25 joint
  for (const BoneStats& b : t.bones) {
    EXPECT_EQ(b.samples, 20u) << b.name;
    EXPECT_NEAR(b.cv, a, 1e-9) << b.name;
  }
  EXPECT_NEAR(t.median_bone_cv, a, 1e-9);
  EXPECT_NEAR(r.median_bone_cv, a, 1e-9);
}

TEST(QualityBones, FaceBonesAreFlaggedAndLeftOutOfTheBodyMedian) {
  using namespace body25;
  QualityInputs in = EmptyRun(10);
  const double a = 0.02, b = 0.2;  // CV of the torso bones and of the face bones
  for (int f = 0; f < 10; ++f) {
    const double body = f % 2 ? 1 + a : 1 - a, face = f % 2 ? 1 + b : 1 - b;
    Skeleton3D p = Scaled(StandingPerson(0), body);
    const Eigen::Vector3d neck = p.joints.col(kNeck).head<3>();
    for (int j : kHeadJoints) p.joints.col(j).head<3>() = neck + face / body * (p.joints.col(j).head<3>() - neck);
    // Only head and torso are estimated: 5 face bones, 5 torso bones.
    for (int j : {kRElbow, kRWrist, kLElbow, kLWrist, kRKnee, kRAnkle, kLKnee, kLAnkle, kLBigToe, kLSmallToe, kLHeel,
                  kRBigToe, kRSmallToe, kRHeel})
      p.joints(3, j) = 0.0;
    in.frames[f].people = {p};
  }
  const QualityReport r = ComputeQualityReport(in);
  const TrackReport& t = Track(r, 0);
  int face_bones = 0;
  for (const BoneStats& bone : t.bones) face_bones += bone.face ? 1 : 0;
  EXPECT_EQ(face_bones, 5);  // Neck-Nose, Nose-Eye x2, Eye-Ear x2
  EXPECT_NEAR(t.median_body_bone_cv, a, 1e-9);
  EXPECT_NEAR(t.median_bone_cv, 0.5 * (a + b), 1e-9);
  EXPECT_NEAR(r.median_body_bone_cv, a, 1e-9);
}

TEST(QualityBones, AsymmetryOfALongerLeftForearm) {
  QualityInputs in = EmptyRun(12);
  for (QualityFrame& frame : in.frames) {
    Skeleton3D p = StandingPerson(0);
    const Eigen::Vector3d elbow = p.joints.col(body25::kLElbow).head<3>();
    p.joints.col(body25::kLWrist).head<3>() = elbow + 1.2 * (p.joints.col(body25::kLWrist).head<3>() - elbow);
    frame.people = {p};
  }
  const QualityReport r = ComputeQualityReport(in);
  const TrackReport& t = Track(r, 0);
  bool found = false;
  for (const SymmetryStats& s : t.symmetry) {
    if (s.left == "LElbow-LWrist") {
      found = true;
      EXPECT_EQ(s.right, "RElbow-RWrist");
      EXPECT_NEAR(s.asymmetry, 0.2 / 1.1, 1e-9);
      EXPECT_EQ(s.samples, 12u);
    } else {
      EXPECT_NEAR(s.asymmetry, 0.0, 1e-6) << s.left;  // the synthetic body is symmetric
    }
  }
  EXPECT_TRUE(found);
  EXPECT_NEAR(t.median_asymmetry, 0.0, 1e-6);
}

TEST(QualityBones, MirroredPairsOfEveryLayoutComeFromTheJointNames) {
  const SkeletonLayout& body25 = Body25Layout();
  const auto bones = LayoutBones(body25);
  const auto pairs = MirroredBonePairs(body25, bones);
  EXPECT_EQ(pairs.size(), 11u);  // shoulders, arms x2, hips, legs x2, eye, ear, toes x2, heel
  for (const auto& [l, r] : pairs) EXPECT_EQ(body25.joint_names[bones[l].second][0], 'L');
  const SkeletonLayout& coco = Coco17Layout();
  const auto coco_pairs = MirroredBonePairs(coco, LayoutBones(coco));
  EXPECT_EQ(coco_pairs.size(), 6u);  // eye, ear, elbow, wrist, knee, ankle; LShoulder-RShoulder mirrors itself
}

TEST(QualityMotion, JitterEqualsAKnownAccelerationAndSkipsGaps) {
  const double fps = 25.0, accel = 2.0;
  QualityInputs in = EmptyRun(20);
  in.fps = fps;
  for (int f = 0; f < 20; ++f) {
    if (f == 10 || f == 11) continue;  // the person is lost for two frames ...
    const double t = f / fps, jump = f >= 12 ? 1.0 : 0.0;  // ... and comes back 1 m away
    in.frames[f].people = {StandingPerson(3, 0.5 * accel * t * t + jump, 0.0)};
  }
  const QualityReport r = ComputeQualityReport(in);
  const TrackReport& t = Track(r, 3);
  for (const JointMotion& m : t.joints) {
    EXPECT_EQ(m.samples, 8u + 6u);  // triples inside 0-9 and 12-19
    EXPECT_NEAR(m.mean_acceleration, accel, 1e-6);
  }
  EXPECT_NEAR(t.mean_acceleration, accel, 1e-6);
  // Speeds at the pair midpoints (f + 0.5) / fps * accel over pairs 0-8 and 12-18.
  double sum = 0;
  for (int f : {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17, 18}) sum += accel * (f + 0.5) / fps;
  EXPECT_NEAR(t.mean_speed, sum / 16, 1e-6);
}

TEST(QualityMotion, UnknownFrameRateGivesNaN) {
  QualityInputs in = EmptyRun(5);
  for (QualityFrame& f : in.frames) f.people = {StandingPerson(0)};
  const QualityReport r = ComputeQualityReport(in);
  EXPECT_TRUE(std::isnan(r.people[0].mean_acceleration));
  EXPECT_EQ(r.people[0].joints[0].samples, 3u);
}

TEST(QualityTimeline, RunsGapsAndTheMainId) {
  QualityInputs in = EmptyRun(10);
  for (int f : {0, 1, 2, 3, 4, 7, 8, 9}) in.frames[f].people.push_back(StandingPerson(1));
  for (int f : {3, 4, 5}) in.frames[f].people.push_back(StandingPerson(2, 1.0, 0.0));
  const QualityReport r = ComputeQualityReport(in);
  ASSERT_EQ(r.people.size(), 2u);
  const TrackReport& one = Track(r, 1);
  EXPECT_EQ(one.frames, 8u);
  EXPECT_EQ(one.first, 0);
  EXPECT_EQ(one.last, 9);
  ASSERT_EQ(one.runs.size(), 2u);
  EXPECT_EQ(one.runs[0], std::make_pair(std::int64_t{0}, std::int64_t{4}));
  EXPECT_EQ(one.runs[1], std::make_pair(std::int64_t{7}, std::int64_t{9}));
  EXPECT_EQ(Track(r, 2).runs.size(), 1u);
  EXPECT_EQ(r.frames, 10u);
  EXPECT_EQ(r.frames_with_person, 9u);  // frame 6 is empty
  EXPECT_DOUBLE_EQ(r.person_fraction(), 0.9);
  EXPECT_EQ(r.main_id, 1);
  EXPECT_DOUBLE_EQ(r.main_id_fraction(), 0.8);
}

PartObservation Part(int view, int person, BodyPart kind) {
  PartObservation p;
  p.view = view;
  p.person_id = person;
  p.part = kind;
  return p;
}

TEST(QualityParts, RatesAndViewsPerFrame) {
  QualityInputs in = EmptyRun(4);
  in.parts_recorded = true;
  for (QualityFrame& f : in.frames) f.people = {StandingPerson(5)};
  in.frames[0].parts = {Part(0, 5, BodyPart::kLeftHand), Part(1, 5, BodyPart::kLeftHand), Part(0, 5, BodyPart::kFace)};
  in.frames[1].parts = {Part(0, 5, BodyPart::kLeftHand), Part(2, 5, BodyPart::kFace), Part(1, 9, BodyPart::kRightHand)};
  in.frames[2].parts = {Part(1, 5, BodyPart::kRightHand), Part(1, 5, BodyPart::kFace)};
  in.frames[3].parts = {Part(2, 5, BodyPart::kFace)};
  const QualityReport r = ComputeQualityReport(in);
  const auto& parts = r.people[0].parts;
  EXPECT_DOUBLE_EQ(parts[0].rate, 0.5);
  EXPECT_DOUBLE_EQ(parts[0].mean_views, 0.75);
  EXPECT_DOUBLE_EQ(parts[1].rate, 0.25);  // person 9's right hand is not person 5's
  EXPECT_DOUBLE_EQ(parts[2].rate, 1.0);
  EXPECT_DOUBLE_EQ(parts[2].mean_views, 1.0);
  EXPECT_DOUBLE_EQ(r.parts[0].rate, 0.5);
  in.parts_recorded = false;
  EXPECT_TRUE(std::isnan(ComputeQualityReport(in).parts[2].rate));
}

TEST(QualityReport, OptionsAndInputsAreChecked) {
  QualityOptions o;
  o.gate_fraction = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.min_track_frames = 0;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_track_frames"), std::string::npos);
  }
  QualityInputs in = EmptyRun(3);
  in.frames[2].frame_id = 1;
  EXPECT_THROW(ComputeQualityReport(in), std::invalid_argument);
  in = EmptyRun(1);
  in.frames[0].people = {StandingPerson(1), StandingPerson(1)};
  EXPECT_THROW(ComputeQualityReport(in), std::invalid_argument);
}

}  // namespace
}  // namespace tcap::quality
