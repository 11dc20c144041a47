#include "fusion/fitting/person_fitter.h"

#include <gtest/gtest.h>

#include "common/body_model/builtin_model.h"
#include "common/geometry/rotation.h"
#include "synthetic/random.h"
#include "synthetic/total_world.h"
#include "fusion/fitting/total_fitter.h"

namespace tcap {
namespace {

double MeanDistance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return (a - b).colwise().norm().mean();
}

Skeleton3D SkeletonFromTruth(const TotalTruth& truth, double noise_m, SyntheticRng& rng) {
  Skeleton3D s;
  s.id = truth.id;
  s.joints.resize(4, 25);
  for (int j = 0; j < 25; ++j) {
    s.joints.col(j) << truth.body25.col(j) + noise_m * Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()), 1.0;
  }
  return s;
}

// Perfect observations of both hands and the face in every view that sees them in front.
std::vector<PartObservation> PerfectParts(const TotalTruth& truth, const std::vector<Camera>& cameras) {
  std::vector<PartObservation> parts;
  for (int v = 0; v < static_cast<int>(cameras.size()); ++v) {
    for (const BodyPart part : {BodyPart::kLeftHand, BodyPart::kRightHand, BodyPart::kFace}) {
      const Eigen::Matrix3Xd& points =
          part == BodyPart::kFace ? truth.face68 : part == BodyPart::kLeftHand ? truth.left_hand : truth.right_hand;
      PartObservation o;
      o.view = v;
      o.person_id = truth.id;
      o.part = part;
      o.keypoints.resize(3, points.cols());
      for (int k = 0; k < points.cols(); ++k) {
        Eigen::Vector2d pixel;
        EXPECT_TRUE(cameras[v].Project(points.col(k), &pixel));
        o.keypoints.col(k) << pixel, 1.0;
      }
      if (part != BodyPart::kFace) {
        o.regressed_pose = truth.params.Joints(part == BodyPart::kLeftHand ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, 15);
        const int wrist = part == BodyPart::kLeftHand ? smplx::kLeftWrist : smplx::kRightWrist;
        o.regressed_orientation =
            MatrixToAxisAngle(cameras[v].R() * BuiltinBodyModel().Pose(truth.params, false).rotations[wrist]);
      }
      o.zeta = o.xi = 1.0;
      parts.push_back(o);
    }
  }
  return parts;
}

struct Errors {
  double body, left, right, face;
};

Errors Compare(const BodyModelParams& fitted, const TotalTruth& truth) {
  const BodyModel& m = BuiltinBodyModel();
  return {MeanDistance(m.Points(fitted, m.keypoints().body25), truth.body25),
          MeanDistance(m.Points(fitted, m.keypoints().left_hand), truth.left_hand),
          MeanDistance(m.Points(fitted, m.keypoints().right_hand), truth.right_hand),
          MeanDistance(m.Points(fitted, m.keypoints().face68), truth.face68)};
}

TotalWorldOptions World() {
  TotalWorldOptions o;
  o.scenario = "gestures";
  o.frame_count = 60;
  return o;
}

TEST(PersonFitter, RecoversTheTruthFromNoiselessInputFromScratch) {
  const TotalWorld world(BuiltinBodyModel(), World());
  SyntheticRng rng(1);
  PersonFitter fitter(BuiltinBodyModel(), world.cameras(), FittingOptions{});
  for (int t : {10, 40}) {
    for (const TotalTruth& truth : world.Truth(t)) {
      const Skeleton3D skeleton = SkeletonFromTruth(truth, 0.0, rng);
      const std::vector<PartObservation> parts = PerfectParts(truth, world.cameras());
      PersonFitInput input;
      input.skeleton = &skeleton;
      for (const PartObservation& p : parts) input.parts.push_back(&p);
      const PersonFitResult result = fitter.Fit(input);
      const Errors e = Compare(result.params, truth);
      EXPECT_LT(e.body, 0.01) << "frame " << t << " person " << truth.id;
      EXPECT_LT(e.left, 0.006) << "frame " << t << " person " << truth.id;
      EXPECT_LT(e.right, 0.006) << "frame " << t << " person " << truth.id;
      EXPECT_LT(e.face, 0.004) << "frame " << t << " person " << truth.id;
      EXPECT_GT(result.hand_views, 0);
    }
  }
}

TEST(PersonFitter, StaysCloseToTheTruthWithNoisyDetectionsOverASequence) {
  const TotalWorld world(BuiltinBodyModel(), World());
  SyntheticRng rng(2);
  TotalFitter fitter(BuiltinBodyModel(), world.cameras(), FittingOptions{});
  Errors sum{0, 0, 0, 0};
  int n = 0;
  for (int t = 0; t < 40; ++t) {
    const TotalFrame frame = world.Frame(t);
    std::vector<Skeleton3D> skeletons;
    for (const TotalTruth& truth : frame.truth) skeletons.push_back(SkeletonFromTruth(truth, 0.015, rng));
    const std::vector<FittedBody> fitted = fitter.Fit(skeletons, frame.parts);
    ASSERT_EQ(fitted.size(), frame.truth.size());
    if (t < 5) continue;
    for (size_t p = 0; p < fitted.size(); ++p) {
      EXPECT_EQ(fitted[p].id, frame.truth[p].id);
      const Errors e = Compare(fitted[p].params, frame.truth[p]);
      sum = {sum.body + e.body, sum.left + e.left, sum.right + e.right, sum.face + e.face};
      ++n;
    }
  }
  EXPECT_LT(sum.body / n, 0.02);   // 1.5 cm noise on the skeleton, averaged by the model
  EXPECT_LT(sum.left / n, 0.025);
  EXPECT_LT(sum.right / n, 0.025);
  EXPECT_LT(sum.face / n, 0.02);
}

TEST(PersonFitter, RejectsObservationsThatDoNotFitTheRig) {
  const TotalWorld world(BuiltinBodyModel(), World());
  PersonFitter fitter(BuiltinBodyModel(), world.cameras(), FittingOptions{});
  SyntheticRng rng(3);
  const TotalTruth truth = world.Truth(0)[0];
  const Skeleton3D skeleton = SkeletonFromTruth(truth, 0.0, rng);
  PartObservation bad;
  bad.view = 99;
  bad.keypoints = Eigen::Matrix3Xd::Zero(3, 21);
  PersonFitInput input;
  input.skeleton = &skeleton;
  input.parts = {&bad};
  EXPECT_THROW(fitter.Fit(input), std::invalid_argument);
  bad.view = 0;
  bad.keypoints = Eigen::Matrix3Xd::Zero(3, 20);
  EXPECT_THROW(fitter.Fit(input), std::invalid_argument);
  input.parts.clear();
  Skeleton3D coco = skeleton;
  coco.joints.conservativeResize(4, 17);
  input.skeleton = &coco;
  EXPECT_THROW(fitter.Fit(input), std::invalid_argument);
}

TEST(FittingOptions, ValidateNamesTheField) {
  FittingOptions o;
  o.hand_2d_weight = -1;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hand_2d_weight"), std::string::npos);
  }
  o = FittingOptions{};
  o.stage1_iterations = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap

namespace tcap {
namespace {

TEST(TotalFitter, FitsPeopleInParallelWithTheSameResultAsOneThread) {
  TotalWorldOptions o;
  o.scenario = "interaction";
  o.frame_count = 12;
  const TotalWorld world(BuiltinBodyModel(), o);
  FittingOptions one, two;
  one.threads = 1;
  two.threads = 2;
  TotalFitter serial(BuiltinBodyModel(), world.cameras(), one), parallel(BuiltinBodyModel(), world.cameras(), two);
  SyntheticRng rng(5);
  for (int t = 0; t < 12; ++t) {
    const TotalFrame frame = world.Frame(t);
    std::vector<Skeleton3D> skeletons;
    for (const TotalTruth& truth : frame.truth) skeletons.push_back(SkeletonFromTruth(truth, 0.01, rng));
    const auto a = serial.Fit(skeletons, frame.parts);
    const auto b = parallel.Fit(skeletons, frame.parts);
    ASSERT_EQ(a.size(), b.size());
    for (size_t p = 0; p < a.size(); ++p) {
      EXPECT_EQ(a[p].id, b[p].id);
      EXPECT_LT((a[p].params.ToVector() - b[p].params.ToVector()).norm(), 1e-9) << "frame " << t << " person " << p;
    }
  }
}

}  // namespace
}  // namespace tcap
