#include "eval/shelf_convert.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/eval/shelf_test_util.h"

namespace tcap {
namespace {

Skeleton3D EmptyBody25() {
  Skeleton3D s;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  return s;
}
void Put(Skeleton3D& s, int j, double x, double y, double z) { s.joints.col(j) << x, y, z, 1.0; }

TEST(MetricsShelfConvert, CopiesLimbJointsAndUsesMidHipAsPelvis) {
  Skeleton3D s = EmptyBody25();
  for (int j = 0; j < 25; ++j) Put(s, j, j, 100 + j, 200 + j);  // every joint distinguishable
  const Shelf15Pose p = Body25ToShelf15(s, HeadModelKind::kReference);
  const int expected[15] = {11, 10, 9, 12, 13, 14, 4, 3, 2, 5, 6, 7, -1, -1, 8};
  for (int i = 0; i < 15; ++i)
    if (expected[i] >= 0) {
      EXPECT_EQ(p.col(i), Eigen::Vector3d(expected[i], 100 + expected[i], 200 + expected[i])) << i;
    }
  // Pelvis is MidHip, not the mean of the hips (which would be joint "10.5").
  EXPECT_EQ(p.col(14).x(), 8.0);
}

TEST(MetricsShelfConvert, ReferenceHeadMatchesHandComputation) {
  Skeleton3D s = EmptyBody25();
  Put(s, 1, 0.0, 0.0, 1.5);     // Neck
  Put(s, 8, 0.0, 0.0, 1.0);     // MidHip
  Put(s, 2, 0.2, 0.1, 1.5);     // RShoulder
  Put(s, 5, -0.2, -0.1, 1.5);   // LShoulder
  Put(s, 17, 0.1, 0.0, 1.7);    // REar
  Put(s, 18, -0.1, 0.1, 1.7);   // LEar
  // By hand: (Neck-MidHip) x (RSh-LSh) = (0,0,0.5) x (0.4,0.2,0) = (-0.1, 0.2, 0);
  // faceDir = (-1, 2, 0)/sqrt(5). Shoulder centre (0,0,1.5), ear centre (0,0.05,1.7),
  // bottom = (0, 0.025, 1.6); top = bottom + 0.125 faceDir + (0,0,0.145).
  const Shelf15Pose p = Body25ToShelf15(s, HeadModelKind::kReference);
  EXPECT_NEAR(p(0, 12), 0.0, 1e-12);
  EXPECT_NEAR(p(1, 12), 0.025, 1e-12);
  EXPECT_NEAR(p(2, 12), 1.6, 1e-12);
  EXPECT_NEAR(p(0, 13), -0.0559017, 1e-7);
  EXPECT_NEAR(p(1, 13), 0.1368034, 1e-7);
  EXPECT_NEAR(p(2, 13), 1.745, 1e-12);
}

TEST(MetricsShelfConvert, ParsesHeadModelKinds) {
  EXPECT_EQ(ParseHeadModelKind("reference"), HeadModelKind::kReference);
  EXPECT_EQ(ParseHeadModelKind("frame"), HeadModelKind::kHeadFrame);
  EXPECT_FALSE(ParseHeadModelKind("nope").has_value());
  EXPECT_STREQ(HeadModelKindName(HeadModelKind::kHeadFrame), "frame");
}

TEST(MetricsShelfConvert, RejectsShortSkeletons) {
  Skeleton3D s;
  s.joints = Eigen::Matrix4Xd::Zero(4, 15);
  EXPECT_THROW(Body25ToShelf15(s, HeadModelKind::kReference), std::invalid_argument);
}

TEST(MetricsHeadFrame, UprightPersonGivesAxesAlongWorld) {
  const ShelfPerson gt = testing::MakeStandingGt(0, 1.0, 2.0);
  const Skeleton3D s = testing::MakeBody25FromGt(gt, 0);
  const HeadFrame f = ComputeHeadFrame(s, 0.5);
  EXPECT_EQ(f.source, HeadOriginSource::kEars);
  EXPECT_TRUE(f.complete);
  EXPECT_TRUE(f.origin.isApprox(0.5 * (s.joints.col(17) + s.joints.col(18)).head<3>()));
  EXPECT_TRUE(f.up.isApprox(Eigen::Vector3d::UnitZ(), 1e-9)) << f.up.transpose();
  EXPECT_TRUE(f.forward.isApprox(Eigen::Vector3d::UnitY(), 1e-9)) << f.forward.transpose();
}

TEST(MetricsHeadFrame, HeadUpFollowsTiltedHeadByBlend) {
  Skeleton3D s = EmptyBody25();
  Put(s, 8, 0, 0, 1.0), Put(s, 1, 0, 0, 1.5), Put(s, 2, 0.18, 0, 1.5), Put(s, 5, -0.18, 0, 1.5);
  // Head tilted 45 degrees forward (+y) about the ear axis (x): ears at neck + 0.2 (0, s, c).
  const double h = 0.2 / std::sqrt(2.0);
  Put(s, 17, 0.075, h, 1.5 + h), Put(s, 18, -0.075, h, 1.5 + h), Put(s, 0, 0, h + 0.1, 1.5 + h - 0.1);
  const Eigen::Vector3d head_up = Eigen::Vector3d(0, 1, 1).normalized();
  EXPECT_TRUE(ComputeHeadFrame(s, 1.0).up.isApprox(head_up, 1e-9));
  EXPECT_TRUE(ComputeHeadFrame(s, 0.0).up.isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  const HeadFrame half = ComputeHeadFrame(s, 0.5);
  EXPECT_TRUE(half.up.isApprox((head_up + Eigen::Vector3d::UnitZ()).normalized(), 1e-9));
  EXPECT_NEAR(half.up.dot(half.forward), 0.0, 1e-12);
  EXPECT_NEAR(half.forward.norm(), 1.0, 1e-12);
  EXPECT_GT(half.forward.y(), 0.5);  // towards the nose
}

TEST(MetricsHeadFrame, FallsBackWhenEarsAreMissing) {
  const ShelfPerson gt = testing::MakeStandingGt(0, 0.0, 0.0);
  Skeleton3D s = testing::MakeBody25FromGt(gt, 0);
  const Eigen::Vector3d ears = 0.5 * (s.joints.col(17) + s.joints.col(18)).head<3>();
  s.joints(3, 17) = 0.0;  // REar missing
  s.joints(3, 18) = 0.0;  // LEar missing
  HeadFrame f = ComputeHeadFrame(s, 0.5);
  EXPECT_EQ(f.source, HeadOriginSource::kEyes);
  EXPECT_FALSE(f.complete);
  EXPECT_LT((f.origin - ears).norm(), 0.04);  // eye centre pushed back towards the ears
  EXPECT_TRUE(f.forward.isApprox(Eigen::Vector3d::UnitY(), 1e-6));
  s.joints(3, 15) = s.joints(3, 16) = s.joints(3, 0) = 0.0;  // no eyes, no nose
  f = ComputeHeadFrame(s, 0.5);
  EXPECT_EQ(f.source, HeadOriginSource::kNeck);
  EXPECT_TRUE(f.forward.isApprox(Eigen::Vector3d::UnitY(), 1e-9));  // from the shoulders
  s.joints.row(3).setZero();
  EXPECT_EQ(ComputeHeadFrame(s, 0.5).source, HeadOriginSource::kNone);
}

// Random heads: torso pitched and yawed, the head pitched and rolled on the neck.
std::vector<std::pair<Skeleton3D, Shelf15Pose>> SyntheticHeads(const HeadModel& m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), pos(-2.0, 2.0), yaw(-3.14, 3.14);
  std::vector<std::pair<Skeleton3D, Shelf15Pose>> out;
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d torso = (Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.3 * angle(rng), Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Matrix3d head = torso * Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(0.5 * angle(rng), Eigen::Vector3d::UnitY());
    const Eigen::Vector3d base(pos(rng), pos(rng), 1.0), neck = base + torso * Eigen::Vector3d(0, 0, 0.5);
    Skeleton3D s = EmptyBody25();
    auto put = [&](int j, const Eigen::Vector3d& v) { s.joints.col(j) << v, 1.0; };
    put(8, base), put(1, neck);
    put(2, neck + torso * Eigen::Vector3d(0.18, 0, 0)), put(5, neck + torso * Eigen::Vector3d(-0.18, 0, 0));
    const Eigen::Vector3d ears = neck + head * Eigen::Vector3d(0, 0.01, 0.2);
    put(17, ears + head * Eigen::Vector3d(0.075, 0, 0)), put(18, ears + head * Eigen::Vector3d(-0.075, 0, 0));
    put(0, ears + head * Eigen::Vector3d(0, 0.1, -0.03));
    const HeadFrame f = ComputeHeadFrame(s, m.up_blend);
    Shelf15Pose g = Shelf15Pose::Zero();
    g.col(12) = f.origin + m.bottom_up * f.up + m.bottom_forward * f.forward;
    g.col(13) = f.origin + m.top_up * f.up + m.top_forward * f.forward;
    out.emplace_back(s, g);
  }
  return out;
}

TEST(MetricsHeadModel, FitRecoversKnownCoefficients) {
  const HeadModel truth{0.75, -0.11, -0.02, 0.09, 0.06};
  const HeadModelFit fit = FitHeadModelToPoses(SyntheticHeads(truth, 200, 3));
  EXPECT_EQ(fit.samples, 200);
  EXPECT_DOUBLE_EQ(fit.model.up_blend, 0.75);
  EXPECT_NEAR(fit.model.bottom_up, truth.bottom_up, 1e-9);
  EXPECT_NEAR(fit.model.bottom_forward, truth.bottom_forward, 1e-9);
  EXPECT_NEAR(fit.model.top_up, truth.top_up, 1e-9);
  EXPECT_NEAR(fit.model.top_forward, truth.top_forward, 1e-9);
  EXPECT_LT(fit.rms_bottom + fit.rms_top, 1e-9);
  ASSERT_EQ(fit.rms_by_blend.size(), DefaultHeadBlendWeights().size());
  for (const auto& [w, rms] : fit.rms_by_blend)
    if (w != 0.75) {
      EXPECT_GT(rms, 1e-4) << "blend " << w << " should not fit as well";
    }
  // The fitted model reproduces the GT head through the public conversion.
  const auto sample = SyntheticHeads(truth, 1, 11).front();
  const Shelf15Pose p = Body25ToShelf15(sample.first, HeadModelKind::kHeadFrame, fit.model);
  EXPECT_LT((p.col(13) - sample.second.col(13)).norm(), 1e-9);
}

TEST(MetricsHeadModel, FitNeedsUsableSamples) {
  EXPECT_THROW(FitHeadModelToPoses({}), std::invalid_argument);
  EXPECT_THROW(FitHeadModelToPoses(SyntheticHeads(HeadModel{}, 3, 1), {}), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
