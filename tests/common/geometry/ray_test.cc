#include "common/geometry/ray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tcap {
namespace {

Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  Ray r;
  r.origin = origin;
  r.direction = direction.normalized();
  return r;
}

// a: the x axis. b: through (3, 1, 2) along (0, 1, 1)/sqrt(2).
// Common normal a.d x b.d = (0, -1, 1)/sqrt(2); (b.o - a.o) . n = (-1 + 2)/sqrt(2), so the
// distance is 1/sqrt(2). Closest points: (3, 0, 0) on a and (3, -0.5, 0.5) on b.
TEST(GeometryRayTest, SkewLinesDistanceMatchesHandComputation) {
  const Ray a = MakeRay({0, 0, 0}, {1, 0, 0});
  const Ray b = MakeRay({3, 1, 2}, {0, 1, 1});
  EXPECT_NEAR(RayRayDistance(a, b), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(RayRayDistance(b, a), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(GeometryRayTest, SkewLinesMidpointMatchesHandComputation) {
  const Ray a = MakeRay({0, 0, 0}, {1, 0, 0});
  const Ray b = MakeRay({3, 1, 2}, {0, 1, 1});
  const Eigen::Vector3d expected(3.0, -0.25, 0.25);
  EXPECT_LT((RayRayMidpoint(a, b) - expected).norm(), 1e-12);
  EXPECT_LT((RayRayMidpoint(b, a) - expected).norm(), 1e-12);
}

// The same x axis against b: through (3, 1, -2) along (0, 1, 1)/sqrt(2). Now
// (b.o - a.o) . n = (-1 - 2)/sqrt(2) is negative; the distance is its magnitude, 3/sqrt(2).
// Closest points: (3, 0, 0) on a and (3, 1.5, -1.5) on b.
TEST(GeometryRayTest, SkewLinesDistanceIsPositiveWhateverTheSideOfTheNormal) {
  const Ray a = MakeRay({0, 0, 0}, {1, 0, 0});
  const Ray b = MakeRay({3, 1, -2}, {0, 1, 1});
  EXPECT_NEAR(RayRayDistance(a, b), 3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(RayRayDistance(b, a), 3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_LT((RayRayMidpoint(a, b) - Eigen::Vector3d(3.0, 0.75, -0.75)).norm(), 1e-12);
}

TEST(GeometryRayTest, SkewLinesDistanceIgnoresWhereOriginsSitOnTheLines) {
  // Moving an origin along its own line (even "behind" it) leaves the line distance alone.
  const Ray a = MakeRay({-10, 0, 0}, {1, 0, 0});
  const Ray b = MakeRay(Eigen::Vector3d(3, 1, 2) + 7.0 * Eigen::Vector3d(0, 1, 1).normalized(), {0, 1, 1});
  EXPECT_NEAR(RayRayDistance(a, b), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_LT((RayRayMidpoint(a, b) - Eigen::Vector3d(3.0, -0.25, 0.25)).norm(), 1e-12);
}

TEST(GeometryRayTest, IntersectingLinesHaveZeroDistance) {
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  const Ray a = MakeRay(p - 2.0 * Eigen::Vector3d(1, 1, 0).normalized(), {1, 1, 0});
  const Ray b = MakeRay(p - 5.0 * Eigen::Vector3d(0, -1, 2).normalized(), {0, -1, 2});
  EXPECT_NEAR(RayRayDistance(a, b), 0.0, 1e-12);
}

TEST(GeometryRayTest, ParallelLinesGiveOriginToLineDistance) {
  const Ray a = MakeRay({0, 0, 0}, {1, 0, 0});
  const Ray b = MakeRay({5, 3, 4}, {1, 0, 0});
  EXPECT_NEAR(RayRayDistance(a, b), 5.0, 1e-12);
  const Ray b_opposite = MakeRay({-2, 3, 4}, {-1, 0, 0});
  EXPECT_NEAR(RayRayDistance(a, b_opposite), 5.0, 1e-12);
  EXPECT_NEAR(RayRayDistance(b_opposite, a), 5.0, 1e-12);
  // Identical lines.
  EXPECT_NEAR(RayRayDistance(a, MakeRay({7, 0, 0}, {1, 0, 0})), 0.0, 1e-12);
}

TEST(GeometryRayTest, PointRayDistanceIsPerpendicularDistanceToTheLine) {
  const Ray r = MakeRay({0, 0, 0}, {1, 0, 0});
  EXPECT_NEAR(PointRayDistance({2, 3, 4}, r), 5.0, 1e-12);
  // The full line counts, also behind the origin.
  EXPECT_NEAR(PointRayDistance({-7, 3, 4}, r), 5.0, 1e-12);
  EXPECT_NEAR(PointRayDistance({9, 0, 0}, r), 0.0, 1e-12);

  // An oblique ray: origin (1, 1, 1), direction (1, 1, 0)/sqrt(2). The point (1, 3, 1) is
  // 2 along y from the origin: 2 sin(45 deg) = sqrt(2) from the line.
  const Ray oblique = MakeRay({1, 1, 1}, {1, 1, 0});
  EXPECT_NEAR(PointRayDistance({1, 3, 1}, oblique), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(PointRayDistance({1, 3, 4}, oblique), std::sqrt(2.0 + 9.0), 1e-12);
}

TEST(GeometryRayTest, MidpointOfRaysThroughAKnownPointIsThatPoint) {
  const Eigen::Vector3d p(0.3, -1.2, 1.7);
  const Eigen::Vector3d c1(4.0, 0.0, 2.5), c2(-1.0, 3.5, 2.0), c3(0.0, -4.0, 0.5);
  const Ray r1 = MakeRay(c1, p - c1), r2 = MakeRay(c2, p - c2), r3 = MakeRay(c3, p - c3);
  EXPECT_LT((RayRayMidpoint(r1, r2) - p).norm(), 1e-12);
  EXPECT_LT((RayRayMidpoint(r2, r3) - p).norm(), 1e-12);
  EXPECT_LT((RayRayMidpoint(r3, r1) - p).norm(), 1e-12);
  EXPECT_NEAR(RayRayDistance(r1, r2), 0.0, 1e-12);
}

}  // namespace
}  // namespace tcap
