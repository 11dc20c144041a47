#include "common/geometry/triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace tcap {
namespace {

constexpr int kWidth = 1032;
constexpr int kHeight = 776;
constexpr double kPi = 3.14159265358979323846;

Camera LookAt(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& target,
              std::vector<double> distortion = {}) {
  Eigen::Matrix3d K;
  K << 1000, 0, 516, 0, 1000, 388, 0, 0, 1;
  return Camera(name, K, CamFromWorldLookingAt(center, target), kWidth, kHeight, std::move(distortion));
}

// 5 cameras on a circle of radius `radius` at 2.5 m height, looking at the origin.
std::vector<Camera> CircleRig(double radius = 4.0, std::vector<double> distortion = {}) {
  std::vector<Camera> cams;
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * kPi * i / 5.0 + 0.3;
    cams.push_back(LookAt("cam" + std::to_string(i), {radius * std::cos(a), radius * std::sin(a), 2.5},
                          Eigen::Vector3d::Zero(), distortion));
  }
  return cams;
}

std::vector<ViewObservation> Observe(const std::vector<Camera>& cams, const Eigen::Vector3d& X) {
  std::vector<ViewObservation> obs;
  for (int c = 0; c < static_cast<int>(cams.size()); ++c) {
    ViewObservation o;
    o.camera = c;
    EXPECT_TRUE(cams[c].Project(X, &o.pixel));
    obs.push_back(o);
  }
  return obs;
}

Eigen::Vector3d RandomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);  // a 2 x 2 x 2 m box around the origin
  return {u(rng), u(rng), u(rng)};
}

// A unit vector in the image plane at a random angle.
Eigen::Vector2d RandomDirection(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 2.0 * kPi);
  const double a = u(rng);
  return {std::cos(a), std::sin(a)};
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1))];
}

TEST(GeometryTriangulationTest, ExactObservationsRecoverThePoint) {
  for (const bool distorted : {false, true}) {
    const auto cams = CircleRig(4.0, distorted ? std::vector<double>{-0.2, 0.05, 1e-3, -1e-3, 0.0}
                                               : std::vector<double>{});
    std::mt19937 rng(1);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d X = RandomPoint(rng);
      const TriangulatedPoint p = Triangulate(cams, Observe(cams, X));
      ASSERT_TRUE(p.valid);
      EXPECT_LT((p.position - X).norm(), 1e-6) << X.transpose();
      EXPECT_EQ(p.inlier_count, 5);
      EXPECT_EQ(p.inlier, std::vector<bool>(5, true));
      EXPECT_LT(p.reprojection_error_px, 1e-5);
      EXPECT_GT(p.quality, 0.999);
      EXPECT_LE(p.quality, 1.0);
    }
  }
}

TEST(GeometryTriangulationTest, TwoExactViewsSuffice) {
  const auto cams = CircleRig();
  const Eigen::Vector3d X(0.2, -0.4, 0.9);
  auto obs = Observe(cams, X);
  obs.erase(obs.begin() + 2, obs.end());
  const TriangulatedPoint p = Triangulate(cams, obs);
  ASSERT_TRUE(p.valid);
  EXPECT_LT((p.position - X).norm(), 1e-6);
  EXPECT_EQ(p.inlier_count, 2);
  // Two views give half the view factor of three or more.
  EXPECT_NEAR(p.quality, 0.5, 1e-3);
}

TEST(GeometryTriangulationTest, GaussianNoiseGivesCentimetreAccuracy) {
  const auto cams = CircleRig();
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<double> errors;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d X = RandomPoint(rng);
    auto obs = Observe(cams, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const TriangulatedPoint p = Triangulate(cams, obs);
    ASSERT_TRUE(p.valid);
    EXPECT_EQ(p.inlier_count, 5);  // 2 px noise is far below the 30 px outlier threshold
    errors.push_back((p.position - X).norm());
  }
  const double median = Quantile(errors, 0.5), p95 = Quantile(errors, 0.95);
  EXPECT_LT(median, 0.01);
  EXPECT_LT(p95, 0.03);
  EXPECT_GT(median, 1e-4);  // the noise was really applied
}

TEST(GeometryTriangulationTest, RobustTriangulationRejectsOneOutlierView) {
  const auto cams = CircleRig();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::uniform_int_distribution<int> pick(0, 4);
  std::uniform_real_distribution<double> offset(150.0, 300.0);
  TriangulationOptions plain;
  plain.outlier_threshold_px = 0.0;
  std::vector<double> robust_errors, plain_errors;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d X = RandomPoint(rng);
    auto obs = Observe(cams, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const int bad = pick(rng);
    obs[bad].pixel += offset(rng) * RandomDirection(rng);

    const TriangulatedPoint robust = Triangulate(cams, obs);
    ASSERT_TRUE(robust.valid);
    robust_errors.push_back((robust.position - X).norm());
    EXPECT_LT(robust_errors.back(), 0.03) << "point " << i;
    EXPECT_FALSE(robust.inlier[bad]) << "point " << i;
    EXPECT_EQ(robust.inlier_count, 4);
    for (int c = 0; c < 5; ++c) {
      if (c == bad) continue;
      EXPECT_TRUE(robust.inlier[c]) << "point " << i << " view " << c;
    }

    const TriangulatedPoint non_robust = Triangulate(cams, obs, plain);
    ASSERT_TRUE(non_robust.valid);
    EXPECT_EQ(non_robust.inlier_count, 5);
    plain_errors.push_back((non_robust.position - X).norm());
  }
  // Without the robust step the outlier drags the point: clearly worse.
  EXPECT_GT(Quantile(plain_errors, 0.5), 0.05);
  EXPECT_GT(Quantile(plain_errors, 0.1), 0.03);
  EXPECT_LT(Quantile(robust_errors, 0.5), 0.01);
}

TEST(GeometryTriangulationTest, RobustTriangulationRejectsTwoOutlierViews) {
  const auto cams = CircleRig();
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> offset(120.0, 300.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d X = RandomPoint(rng);
    auto obs = Observe(cams, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const int bad1 = i % 5, bad2 = (bad1 + 1 + (i / 5) % 4) % 5;  // every pair of views
    obs[bad1].pixel += offset(rng) * RandomDirection(rng);
    obs[bad2].pixel += offset(rng) * RandomDirection(rng);
    const TriangulatedPoint p = Triangulate(cams, obs);
    ASSERT_TRUE(p.valid);
    EXPECT_LT((p.position - X).norm(), 0.03) << "point " << i;
    EXPECT_EQ(p.inlier_count, 3);
    EXPECT_FALSE(p.inlier[bad1]);
    EXPECT_FALSE(p.inlier[bad2]);
  }
}

TEST(GeometryTriangulationTest, LowWeightViewPullsLessThanHighWeightView) {
  const auto cams = CircleRig();
  TriangulationOptions opt;
  opt.outlier_threshold_px = 0.0;  // keep the bad view in: only its weight should matter
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X = RandomPoint(rng);
    auto obs = Observe(cams, X);
    obs[0].pixel += 25.0 * RandomDirection(rng);
    obs[0].weight = 1.0;
    const double err_high = (Triangulate(cams, obs, opt).position - X).norm();
    obs[0].weight = 0.1;
    const double err_low = (Triangulate(cams, obs, opt).position - X).norm();
    EXPECT_GT(err_high, 0.01);
    EXPECT_LT(err_low, 0.2 * err_high) << "point " << i;
    // Weight 0 drops the view: the other four are exact.
    obs[0].weight = 0.0;
    const TriangulatedPoint dropped = Triangulate(cams, obs, opt);
    ASSERT_TRUE(dropped.valid);
    EXPECT_LT((dropped.position - X).norm(), 1e-6);
    EXPECT_FALSE(dropped.inlier[0]);
    EXPECT_EQ(dropped.inlier_count, 4);
  }
}

TEST(GeometryTriangulationTest, WeightsAlsoApplyToTheLinearSolution) {
  // Without refinement the weighted DLT alone must discount the low-weight view.
  const auto cams = CircleRig();
  TriangulationOptions opt;
  opt.outlier_threshold_px = 0.0;
  opt.refine_iterations = 0;
  std::mt19937 rng(8);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X = RandomPoint(rng);
    auto obs = Observe(cams, X);
    obs[0].pixel += 25.0 * RandomDirection(rng);
    obs[0].weight = 1.0;
    const double err_high = (Triangulate(cams, obs, opt).position - X).norm();
    obs[0].weight = 0.1;
    const double err_low = (Triangulate(cams, obs, opt).position - X).norm();
    EXPECT_GT(err_high, 0.01);
    EXPECT_LT(err_low, 0.2 * err_high) << "point " << i;
  }
}

TEST(GeometryTriangulationTest, ConsensusCountsInlierWeightNotViewCount) {
  // Views 0 and 1 (weight 0.2) see Y, views 2 and 3 (weight 1) see X, 0.6 m away. Both
  // camps have two views; the heavier one must win.
  const auto cams = CircleRig();
  const Eigen::Vector3d X(0.3, -0.2, 0.5), Y(-0.3, 0.2, 0.3);
  std::vector<ViewObservation> obs(4);
  for (int c = 0; c < 4; ++c) {
    obs[c].camera = c;
    obs[c].weight = c < 2 ? 0.2 : 1.0;
    ASSERT_TRUE(cams[c].Project(c < 2 ? Y : X, &obs[c].pixel));
  }
  const TriangulatedPoint p = Triangulate(cams, obs);
  ASSERT_TRUE(p.valid);
  EXPECT_LT((p.position - X).norm(), 1e-6);
  EXPECT_EQ(p.inlier, (std::vector<bool>{false, false, true, true}));
  // Swap the weights: now Y wins.
  for (auto& o : obs) o.weight = 1.2 - o.weight;
  const TriangulatedPoint q = Triangulate(cams, obs);
  ASSERT_TRUE(q.valid);
  EXPECT_LT((q.position - Y).norm(), 1e-6);
  EXPECT_EQ(q.inlier, (std::vector<bool>{true, true, false, false}));
}

TEST(GeometryTriangulationTest, QualityFollowsWeights) {
  const auto cams = CircleRig();
  auto obs = Observe(cams, {0.1, 0.2, 0.3});
  for (auto& o : obs) o.weight = 0.5;
  const TriangulatedPoint p = Triangulate(cams, obs);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.quality, 0.5, 1e-3);
}

TEST(GeometryTriangulationTest, TooFewValidObservationsIsInvalid) {
  const auto cams = CircleRig();
  const Eigen::Vector3d X(0.1, 0.2, 0.3);
  auto obs = Observe(cams, X);

  EXPECT_FALSE(Triangulate(cams, {}).valid);
  EXPECT_FALSE(Triangulate(cams, {obs[0]}).valid);

  // Zero- and negative-weight views do not count.
  auto two = std::vector<ViewObservation>{obs[0], obs[1]};
  two[1].weight = 0.0;
  EXPECT_FALSE(Triangulate(cams, two).valid);
  two[1].weight = -1.0;
  EXPECT_FALSE(Triangulate(cams, two).valid);

  TriangulationOptions opt;
  opt.min_views = 4;
  const std::vector<ViewObservation> three(obs.begin(), obs.begin() + 3);
  const TriangulatedPoint p3 = Triangulate(cams, three, opt);
  EXPECT_FALSE(p3.valid);
  EXPECT_EQ(p3.inlier, std::vector<bool>(3, false));
  const std::vector<ViewObservation> four(obs.begin(), obs.begin() + 4);
  EXPECT_TRUE(Triangulate(cams, four, opt).valid);
  // Also without the robust step.
  opt.outlier_threshold_px = 0.0;
  EXPECT_FALSE(Triangulate(cams, three, opt).valid);
  EXPECT_TRUE(Triangulate(cams, four, opt).valid);
  opt.outlier_threshold_px = 30.0;

  // Robust: 4 views needed, but one of the four is an outlier -> only 3 inliers -> invalid.
  auto four_bad = four;
  four_bad[2].pixel += Eigen::Vector2d(200.0, -150.0);
  EXPECT_FALSE(Triangulate(cams, four_bad, opt).valid);
}

TEST(GeometryTriangulationTest, OutOfRangeCameraIndexThrows) {
  const auto cams = CircleRig();
  auto obs = Observe(cams, {0.1, 0.2, 0.3});
  obs[3].camera = 5;
  EXPECT_THROW(Triangulate(cams, obs), std::out_of_range);
  obs[3].camera = -1;
  EXPECT_THROW(Triangulate(cams, obs), std::out_of_range);
}

TEST(GeometryTriangulationTest, OptionsValidate) {
  EXPECT_NO_THROW(TriangulationOptions{}.Validate());
  TriangulationOptions o;
  o.min_views = 1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.min_views = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = {};
  o.outlier_threshold_px = -1.0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.outlier_threshold_px = std::nan("");
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.outlier_threshold_px = 0.0;  // robust off is allowed
  EXPECT_NO_THROW(o.Validate());
  o = {};
  o.refine_iterations = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o.refine_iterations = 0;
  EXPECT_NO_THROW(o.Validate());
}

// Root-mean-square reprojection error (px) of X over the observations.
double RmsReprojection(const std::vector<Camera>& cams, const std::vector<ViewObservation>& obs,
                       const Eigen::Vector3d& X) {
  double sum = 0.0;
  for (const auto& o : obs) {
    Eigen::Vector2d px;
    EXPECT_TRUE(cams[o.camera].Project(X, &px));
    sum += (px - o.pixel).squaredNorm();
  }
  return std::sqrt(sum / obs.size());
}

TEST(GeometryTriangulationTest, RefinementReducesReprojectionError) {
  // Cameras at very different distances, so the algebraic DLT error is far from the
  // reprojection error that the refinement minimises.
  std::vector<Camera> cams;
  const double radii[] = {1.8, 2.5, 4.0, 7.0, 11.0};
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * kPi * i / 5.0;
    cams.push_back(LookAt("cam" + std::to_string(i), {radii[i] * std::cos(a), radii[i] * std::sin(a), 2.5},
                          Eigen::Vector3d::Zero()));
  }
  TriangulationOptions dlt_only;
  dlt_only.refine_iterations = 0;
  dlt_only.outlier_threshold_px = 0.0;
  TriangulationOptions refined = dlt_only;
  refined.refine_iterations = 5;

  std::mt19937 rng(6);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  double sum_dlt = 0.0, sum_refined = 0.0;
  int strictly_better = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d X(u(rng), u(rng), 1.0 + u(rng));
    auto obs = Observe(cams, X);
    for (auto& o : obs) o.pixel += Eigen::Vector2d(noise(rng), noise(rng));
    const TriangulatedPoint a = Triangulate(cams, obs, dlt_only);
    const TriangulatedPoint b = Triangulate(cams, obs, refined);
    ASSERT_TRUE(a.valid);
    ASSERT_TRUE(b.valid);
    const double ea = RmsReprojection(cams, obs, a.position);
    const double eb = RmsReprojection(cams, obs, b.position);
    EXPECT_LE(eb, ea + 1e-9) << "point " << i;  // Gauss-Newton on this cost never ends worse
    if (eb < ea - 1e-3) ++strictly_better;
    sum_dlt += ea;
    sum_refined += eb;
  }
  EXPECT_GT(strictly_better, 100);
  EXPECT_LT(sum_refined, 0.99 * sum_dlt);
}

TEST(GeometryTriangulationTest, PointBehindTheCamerasIsInvalid) {
  // Two cameras facing the same way; a point "seen" by both but placed behind them
  // solves fine algebraically and must still be rejected.
  const Camera a = LookAt("a", {0, -4, 1}, {0, 0, 1});
  const Camera b = LookAt("b", {1, -4, 1}, {1, 0, 1});
  const std::vector<Camera> cams = {a, b};
  // Pixels of a point in front of both, mirrored through the centres: the rays' lines
  // meet behind the cameras at (0.5, -6, 1).
  const Eigen::Vector3d behind(0.5, -6.0, 1.0);
  std::vector<ViewObservation> obs(2);
  for (int c = 0; c < 2; ++c) {
    const Eigen::Vector3d mirror = 2.0 * cams[c].center() - behind;
    obs[c].camera = c;
    ASSERT_TRUE(cams[c].Project(mirror, &obs[c].pixel));
  }
  EXPECT_FALSE(Triangulate(cams, obs).valid);
}

}  // namespace
}  // namespace tcap
