#include "common/geometry/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace tcap {
namespace {

using ::testing::HasSubstr;

constexpr int kWidth = 1032;
constexpr int kHeight = 776;

Eigen::Matrix3d MakeK(double f = 1000.0, double cx = 516.0, double cy = 388.0) {
  Eigen::Matrix3d K;
  K << f, 0, cx, 0, f, cy, 0, 0, 1;
  return K;
}

Eigen::Matrix<double, 3, 4> Pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Matrix<double, 3, 4> m;
  m << R, t;
  return m;
}

// A camera at `center` looking at `target`, world z up, image y down.
Camera LookAt(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& target,
              std::vector<double> distortion = {}) {
  return Camera(name, MakeK(), CamFromWorldLookingAt(center, target), kWidth, kHeight, std::move(distortion));
}

const std::vector<double> kDistortion = {-0.2, 0.05, 1e-3, -1e-3, 0.0};

// Message of the std::invalid_argument thrown by constructing the camera, or "" if none.
template <typename Fn>
std::string InvalidArgumentMessage(Fn&& make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GeometryCameraTest, ConstructorAcceptsValidCamera) {
  const Camera cam("ok", MakeK(), Pose(Eigen::Matrix3d::Identity(), {0, 0, 3}), kWidth, kHeight, kDistortion);
  EXPECT_EQ(cam.name(), "ok");
  EXPECT_EQ(cam.width(), kWidth);
  EXPECT_EQ(cam.height(), kHeight);
  EXPECT_EQ(cam.distortion(), kDistortion);
  EXPECT_TRUE(cam.K().isApprox(MakeK()));
  EXPECT_TRUE(cam.cam_from_world().isApprox(Pose(Eigen::Matrix3d::Identity(), {0, 0, 3})));
  // Every supported coefficient count.
  for (size_t n : {0u, 4u, 5u, 8u}) {
    EXPECT_NO_THROW(Camera("ok", MakeK(), Pose(Eigen::Matrix3d::Identity(), {0, 0, 3}), kWidth, kHeight,
                           std::vector<double>(n, 0.0)))
        << n;
  }
}

TEST(GeometryCameraTest, ConstructorRejectsNonRotation) {
  const Eigen::Vector3d t(0, 0, 3);
  const std::vector<Eigen::Matrix3d> bad = {
      2.0 * Eigen::Matrix3d::Identity(),                   // scaled
      Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix(),  // reflection, det -1
      (Eigen::Matrix3d() << 1, 0.1, 0, 0, 1, 0, 0, 0, 1).finished(),  // sheared
      Eigen::Matrix3d::Zero(),
  };
  for (const auto& R : bad) {
    const std::string msg =
        InvalidArgumentMessage([&] { Camera("cam_rot", MakeK(), Pose(R, t), kWidth, kHeight); });
    EXPECT_THAT(msg, HasSubstr("cam_rot")) << R;
  }
}

TEST(GeometryCameraTest, ConstructorRejectsNonPositiveFocal) {
  const auto pose = Pose(Eigen::Matrix3d::Identity(), {0, 0, 3});
  Eigen::Matrix3d K = MakeK();
  K(0, 0) = 0.0;
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_fx", K, pose, kWidth, kHeight); }), HasSubstr("cam_fx"));
  K = MakeK();
  K(1, 1) = -1000.0;
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_fy", K, pose, kWidth, kHeight); }), HasSubstr("cam_fy"));
  K = MakeK();
  K(0, 0) = std::nan("");
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_nan", K, pose, kWidth, kHeight); }), HasSubstr("cam_nan"));
}

TEST(GeometryCameraTest, ConstructorRejectsBadLastRowOfK) {
  const auto pose = Pose(Eigen::Matrix3d::Identity(), {0, 0, 3});
  Eigen::Matrix3d K = MakeK();
  K(2, 2) = 2.0;
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_k22", K, pose, kWidth, kHeight); }), HasSubstr("cam_k22"));
  K = MakeK();
  K(2, 0) = 0.5;
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_k20", K, pose, kWidth, kHeight); }), HasSubstr("cam_k20"));
  K = MakeK();
  K(1, 0) = 3.0;
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_k10", K, pose, kWidth, kHeight); }), HasSubstr("cam_k10"));
}

TEST(GeometryCameraTest, ConstructorRejectsBadImageSize) {
  const auto pose = Pose(Eigen::Matrix3d::Identity(), {0, 0, 3});
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_w", MakeK(), pose, 0, kHeight); }), HasSubstr("cam_w"));
  EXPECT_THAT(InvalidArgumentMessage([&] { Camera("cam_h", MakeK(), pose, kWidth, -5); }), HasSubstr("cam_h"));
}

TEST(GeometryCameraTest, ConstructorRejectsWrongDistortionCount) {
  const auto pose = Pose(Eigen::Matrix3d::Identity(), {0, 0, 3});
  for (size_t n : {1u, 2u, 3u, 6u, 7u, 9u, 12u}) {
    const std::string msg = InvalidArgumentMessage(
        [&] { Camera("cam_dist", MakeK(), pose, kWidth, kHeight, std::vector<double>(n, 0.0)); });
    EXPECT_THAT(msg, HasSubstr("cam_dist")) << n << " coefficients";
  }
  const std::string msg = InvalidArgumentMessage(
      [&] { Camera("cam_inf", MakeK(), pose, kWidth, kHeight, {0.1, INFINITY, 0, 0}); });
  EXPECT_THAT(msg, HasSubstr("cam_inf"));
}

TEST(GeometryCameraTest, CenterIsMinusRTransposeT) {
  // R = rotation by +90 deg about z, t = (1, 2, 3): R^T t = (2, -1, 3), so C = (-2, 1, -3).
  Eigen::Matrix3d R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Camera cam("c", MakeK(), Pose(R, {1, 2, 3}), kWidth, kHeight);
  EXPECT_LT((cam.center() - Eigen::Vector3d(-2, 1, -3)).norm(), 1e-12);
  EXPECT_NEAR(cam.Depth(cam.center()), 0.0, 1e-12);

  const Eigen::Matrix3d R2 = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t2(0.4, -1.5, 5.0);
  const Camera cam2("c2", MakeK(), Pose(R2, t2), kWidth, kHeight);
  EXPECT_LT((cam2.center() - (-R2.transpose() * t2)).norm(), 1e-12);
  EXPECT_LT((R2 * cam2.center() + t2).norm(), 1e-12);
  EXPECT_TRUE(cam2.projection().isApprox(MakeK() * Pose(R2, t2)));
}

TEST(GeometryCameraTest, ProjectMatchesHandComputedPinholeAndDistortion) {
  const auto pose = Pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const Camera pinhole("p", MakeK(), pose, kWidth, kHeight);
  Eigen::Vector2d px;
  ASSERT_TRUE(pinhole.Project({0.6, 0.4, 2.0}, &px));  // normalised (0.3, 0.2)
  EXPECT_LT((px - Eigen::Vector2d(816.0, 588.0)).norm(), 1e-9);
  EXPECT_NEAR(pinhole.Depth({0.6, 0.4, 2.0}), 2.0, 1e-12);

  // Normalised (0.3, 0.2): r2 = 0.13, radial = 1 + 0.13 (-0.2 + 0.13 * 0.05) = 0.974845,
  // x' = 0.3 radial + 2 p1 x y + p2 (r2 + 2 x^2) = 0.2924535 + 0.00012 - 0.00031 = 0.2922635,
  // y' = 0.2 radial + p1 (r2 + 2 y^2) + 2 p2 x y = 0.194969 + 0.00021 - 0.00012 = 0.195059.
  const Camera distorted("d", MakeK(), pose, kWidth, kHeight, kDistortion);
  ASSERT_TRUE(distorted.Project({0.6, 0.4, 2.0}, &px));
  EXPECT_LT((px - Eigen::Vector2d(516.0 + 292.2635, 388.0 + 195.059)).norm(), 1e-9);

  // Rational model (8 coefficients): radial = (1 + k1 r2) / (1 + k4 r2) with k1 = 0.1, k4 = 0.2:
  // r2 = 0.13 -> 1.013 / 1.026.
  const Camera rational("r", MakeK(), pose, kWidth, kHeight, {0.1, 0, 0, 0, 0, 0.2, 0, 0});
  ASSERT_TRUE(rational.Project({0.6, 0.4, 2.0}, &px));
  const double radial = 1.013 / 1.026;
  EXPECT_LT((px - Eigen::Vector2d(516.0 + 300.0 * radial, 388.0 + 200.0 * radial)).norm(), 1e-9);
}

TEST(GeometryCameraTest, BackProjectedRayPassesThroughProjectedPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const bool with_distortion : {false, true}) {
    const Camera cam = LookAt("c", {4.0, 1.0, 2.5}, {0, 0, 0}, with_distortion ? kDistortion : std::vector<double>{});
    int projected = 0;
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d X(u(rng), u(rng), u(rng));
      Eigen::Vector2d px;
      ASSERT_TRUE(cam.Project(X, &px));
      if (!cam.InImage(px)) continue;
      ++projected;
      const Ray ray = cam.BackProject(px);
      EXPECT_LT((ray.origin - cam.center()).norm(), 1e-12);
      EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-12);
      EXPECT_LT(PointRayDistance(X, ray), 1e-9) << "distortion " << with_distortion << " point " << X.transpose();
      EXPECT_GT(ray.direction.dot(X - cam.center()), 0.0);  // the ray points at the point, not away
    }
    EXPECT_GT(projected, 100);
  }
}

TEST(GeometryCameraTest, UndistortInvertsDistortionOverTheImage) {
  const Camera cam = LookAt("c", {4.0, 1.0, 2.5}, {0, 0, 0}, kDistortion);
  const Eigen::Matrix3d K_inv = cam.K().inverse();
  double max_err = 0.0, max_shift = 0.0;
  for (double y = 0; y <= kHeight - 1; y += kHeight / 16.0) {
    for (double x = 0; x <= kWidth - 1; x += kWidth / 16.0) {
      // Ideal (undistorted) pixel -> a world point on its ray -> distorted pixel -> back.
      const Eigen::Vector2d ideal(x, y);
      const Eigen::Vector3d X = cam.R().transpose() * (3.0 * (K_inv * ideal.homogeneous()) - cam.t());
      Eigen::Vector2d measured;
      ASSERT_TRUE(cam.Project(X, &measured));
      max_shift = std::max(max_shift, (measured - ideal).norm());
      max_err = std::max(max_err, (cam.Undistort(measured) - ideal).norm());

      // Measured pixel on the grid -> undistorted -> re-distorted by projection.
      const Eigen::Vector2d grid(x, y);
      const Eigen::Vector2d und = cam.Undistort(grid);
      const Eigen::Vector3d Y = cam.R().transpose() * (2.0 * (K_inv * und.homogeneous()) - cam.t());
      Eigen::Vector2d back;
      ASSERT_TRUE(cam.Project(Y, &back));
      max_err = std::max(max_err, (back - grid).norm());
    }
  }
  EXPECT_LT(max_err, 1e-6);
  EXPECT_GT(max_shift, 20.0);  // the distortion is strong enough for the test to mean something
}

TEST(GeometryCameraTest, UndistortIsIdentityWithoutDistortion) {
  const Camera cam = LookAt("c", {4.0, 1.0, 2.5}, {0, 0, 0});
  const Eigen::Vector2d px(12.5, 700.25);
  EXPECT_LT((cam.Undistort(px) - px).norm(), 1e-12);
}

TEST(GeometryCameraTest, PointsBehindTheCameraAreNotProjected) {
  const Camera cam("c", MakeK(), Pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()), kWidth, kHeight,
                   kDistortion);
  const Eigen::Vector2d sentinel(-123.0, 456.0);
  Eigen::Vector2d px = sentinel;
  EXPECT_FALSE(cam.Project({0.1, 0.1, -2.0}, &px));
  EXPECT_EQ(px, sentinel);
  EXPECT_FALSE(cam.Project({0.0, 0.0, 0.0}, &px));
  EXPECT_FALSE(cam.Project({0.0, 0.0, 5e-4}, &px));  // within 1 mm of the centre plane
  EXPECT_EQ(px, sentinel);
  EXPECT_LT(cam.Depth({0.1, 0.1, -2.0}), 0.0);
  EXPECT_TRUE(cam.Project({0.0, 0.0, 0.01}, &px));
  EXPECT_LT((px - Eigen::Vector2d(516, 388)).norm(), 1e-9);

  // A camera looking at the origin from +x: a point beyond its centre (further +x) is behind it.
  const Camera look = LookAt("l", {4.0, 0.0, 2.5}, {0, 0, 0});
  EXPECT_FALSE(look.Project({6.0, 0.0, 3.75}, &px));
  EXPECT_TRUE(look.Project({0.0, 0.0, 0.0}, &px));
  EXPECT_LT((px - Eigen::Vector2d(516, 388)).norm(), 1e-9);  // the target lands on the principal point
  EXPECT_NEAR(look.Depth({0, 0, 0}), std::sqrt(16.0 + 6.25), 1e-12);
}

TEST(GeometryCameraTest, InImage) {
  const Camera cam = LookAt("c", {4.0, 0.0, 2.5}, {0, 0, 0});
  EXPECT_TRUE(cam.InImage({0.0, 0.0}));
  EXPECT_TRUE(cam.InImage({516.0, 388.0}));
  EXPECT_TRUE(cam.InImage({kWidth - 1.0, kHeight - 1.0}));
  EXPECT_FALSE(cam.InImage({-0.5, 100.0}));
  EXPECT_FALSE(cam.InImage({100.0, -0.5}));
  EXPECT_FALSE(cam.InImage({kWidth + 0.0, 100.0}));
  EXPECT_FALSE(cam.InImage({100.0, kHeight + 0.0}));
  EXPECT_FALSE(cam.InImage({5000.0, 5000.0}));
}

std::vector<Camera> TwoCameras() {
  return {LookAt("a", {4.0, 0.5, 2.5}, {0, 0, 0.8}), LookAt("b", {-1.0, 3.8, 2.2}, {0.2, -0.1, 1.0})};
}

TEST(GeometryCameraTest, FundamentalMatrixSatisfiesEpipolarConstraint) {
  const auto cams = TwoCameras();
  const Camera& a = cams[0];
  const Camera& b = cams[1];
  const Eigen::Matrix3d F = FundamentalMatrix(a, b);
  ASSERT_GT(F.norm(), 0.0);
  const Eigen::Matrix3d Fn = F / F.norm();

  // Epipoles: the other camera's centre projected. F e_a = 0 and e_b^T F = 0.
  const Eigen::Vector3d ea_h = a.projection() * b.center().homogeneous();
  const Eigen::Vector3d eb_h = b.projection() * a.center().homogeneous();
  EXPECT_LT((Fn * ea_h).norm() / ea_h.norm(), 1e-12);
  EXPECT_LT((eb_h.transpose() * Fn).norm() / eb_h.norm(), 1e-12);
  EXPECT_NEAR(Fn.determinant(), 0.0, 1e-12);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d X(u(rng), u(rng), 1.0 + u(rng));
    Eigen::Vector2d xa, xb;
    ASSERT_TRUE(a.Project(X, &xa));
    ASSERT_TRUE(b.Project(X, &xb));
    const double algebraic = xb.homogeneous().dot(Fn * xa.homogeneous());
    EXPECT_LT(std::abs(algebraic) / (xa.homogeneous().norm() * xb.homogeneous().norm()), 1e-12);
    EXPECT_LT(SymmetricEpipolarDistance(F, xa, xb), 1e-6);

    // A wrong match (the projection of another point) is off its epipolar line.
    const Eigen::Vector3d Y = X + Eigen::Vector3d(0.3, -0.2, 0.25);
    Eigen::Vector2d yb;
    ASSERT_TRUE(b.Project(Y, &yb));
    EXPECT_GT(SymmetricEpipolarDistance(F, xa, yb), 1.0);
  }
}

TEST(GeometryCameraTest, FundamentalMatrixIsTransposedForSwappedCameras) {
  const auto cams = TwoCameras();
  const Eigen::Matrix3d F_ba = FundamentalMatrix(cams[0], cams[1]);
  const Eigen::Matrix3d F_ab = FundamentalMatrix(cams[1], cams[0]);
  // Equal up to scale: compare the normalised matrices (sign fixed by the largest entry).
  Eigen::Matrix3d x = F_ba.transpose() / F_ba.norm(), y = F_ab / F_ab.norm();
  Eigen::Index r, c;
  x.cwiseAbs().maxCoeff(&r, &c);
  if (x(r, c) * y(r, c) < 0) y = -y;
  EXPECT_LT((x - y).norm(), 1e-12);
}

TEST(GeometryCameraTest, SymmetricEpipolarDistanceOfRectifiedPairIsVerticalOffset) {
  // Same K and R, baseline along the camera x axis: epipolar lines are image rows in both
  // views, so moving x_b by d rows puts it d px from its line and x_a d px from x_b's line.
  const auto R = Eigen::Matrix3d::Identity();
  const Camera a("a", MakeK(), Pose(R, {0, 0, 0}), kWidth, kHeight);
  const Camera b("b", MakeK(), Pose(R, {-0.5, 0, 0}), kWidth, kHeight);
  const Eigen::Matrix3d F = FundamentalMatrix(a, b);
  Eigen::Vector2d xa, xb;
  ASSERT_TRUE(a.Project({0.3, -0.2, 3.0}, &xa));
  ASSERT_TRUE(b.Project({0.3, -0.2, 3.0}, &xb));
  EXPECT_NEAR(xa.y(), xb.y(), 1e-9);
  EXPECT_NEAR(SymmetricEpipolarDistance(F, xa, xb), 0.0, 1e-9);
  EXPECT_NEAR(SymmetricEpipolarDistance(F, xa, xb + Eigen::Vector2d(0, 7.0)), 7.0, 1e-9);
  EXPECT_NEAR(SymmetricEpipolarDistance(F, xa, xb + Eigen::Vector2d(0, -2.5)), 2.5, 1e-9);
  // Moving along the line (disparity) changes nothing.
  EXPECT_NEAR(SymmetricEpipolarDistance(F, xa, xb + Eigen::Vector2d(40.0, 0)), 0.0, 1e-9);
}

// Distance of pixel x (in camera `cam`) to the image of the ray `ray`, measured without F:
// the line through the projections of two points of the ray.
double DistanceToImageOfRay(const Camera& cam, const Ray& ray, const Eigen::Vector2d& x) {
  Eigen::Vector2d p, q;
  EXPECT_TRUE(cam.Project(ray.origin + 2.0 * ray.direction, &p));
  EXPECT_TRUE(cam.Project(ray.origin + 6.0 * ray.direction, &q));
  const Eigen::Vector2d dir = (q - p).normalized();
  const Eigen::Vector2d v = x - p;
  return std::abs(v.x() * dir.y() - v.y() * dir.x());
}

TEST(GeometryCameraTest, SymmetricEpipolarDistanceForPointMovedOffItsLine) {
  const auto cams = TwoCameras();
  const Camera& a = cams[0];
  const Camera& b = cams[1];
  const Eigen::Matrix3d F = FundamentalMatrix(a, b);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X(u(rng), u(rng), 1.0 + u(rng));
    Eigen::Vector2d xa, xb;
    ASSERT_TRUE(a.Project(X, &xa));
    ASSERT_TRUE(b.Project(X, &xb));
    // The epipolar line of x_a in b, found geometrically: the image of x_a's ray.
    const Ray ray_a = a.BackProject(xa);
    Eigen::Vector2d p, q;
    ASSERT_TRUE(b.Project(ray_a.origin + 2.0 * ray_a.direction, &p));
    ASSERT_TRUE(b.Project(ray_a.origin + 6.0 * ray_a.direction, &q));
    const Eigen::Vector2d along = (q - p).normalized();
    const Eigen::Vector2d normal(-along.y(), along.x());
    const double d = 6.0;
    const Eigen::Vector2d moved = xb + d * normal;
    ASSERT_NEAR(DistanceToImageOfRay(b, ray_a, moved), d, 1e-6);
    // The other half: x_a to the image of the moved pixel's ray in a.
    const double da = DistanceToImageOfRay(a, b.BackProject(moved), xa);
    EXPECT_NEAR(SymmetricEpipolarDistance(F, xa, moved), 0.5 * (d + da), 1e-6);
    EXPECT_GT(da, 0.1);
  }
}

}  // namespace
}  // namespace tcap

namespace tcap {
namespace {

TEST(GeometryCameraTest, LookingAtPutsTheTargetOnTheOpticalAxisUpright) {
  const Eigen::Vector3d center(3.0, -2.0, 2.5), target(0.2, 0.1, 1.0);
  const Camera cam("c", MakeK(), CamFromWorldLookingAt(center, target), kWidth, kHeight);
  Eigen::Vector2d px, above;
  ASSERT_TRUE(cam.Project(target, &px));
  EXPECT_NEAR((px - cam.K().col(2).head<2>()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((cam.center() - center).norm(), 0.0, 1e-12);
  ASSERT_TRUE(cam.Project(target + Eigen::Vector3d(0, 0, 0.5), &above));
  EXPECT_LT(above.y(), px.y());  // world up is image up
  EXPECT_THROW(CamFromWorldLookingAt({0, 0, 3}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace tcap

namespace tcap {
namespace {

TEST(GeometryCameraTest, ProjectionJacobianMatchesCentralDifferences) {
  for (const auto& distortion : {std::vector<double>{}, kDistortion}) {
    const Camera camera = LookAt("j", Eigen::Vector3d(4, 1, 2.5), Eigen::Vector3d(0, 0, 1), distortion);
    const Eigen::Vector3d X(0.3, -0.4, 1.2);
    Eigen::Vector2d pixel, plain;
    Eigen::Matrix<double, 2, 3> jacobian;
    ASSERT_TRUE(camera.Project(X, &pixel, &jacobian));
    ASSERT_TRUE(camera.Project(X, &plain));
    EXPECT_LT((pixel - plain).norm(), 1e-12);
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      h(a) = 1e-6;
      Eigen::Vector2d plus, minus;
      camera.Project(X + h, &plus);
      camera.Project(X - h, &minus);
      EXPECT_LT((jacobian.col(a) - (plus - minus) / 2e-6).norm(), 1e-3) << "axis " << a;
    }
  }
}

}  // namespace
}  // namespace tcap
