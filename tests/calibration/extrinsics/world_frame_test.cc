#include "calibration/extrinsics/world_frame.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

namespace tcap {
namespace {

// A 1.75 m person standing at (1, 2) in a true world, seen in a reconstruction that is
// rotated, shifted and at a third of the scale: the world frame puts them upright, at
// metric size, on the floor.
TEST(UnitWorldFrame, UprightMetricAndOnTheFloor) {
  const double height = 1.75;
  const Eigen::Vector3d at(1, 2, 0);
  std::vector<FramePoint> truth;
  for (int f = 0; f < 20; ++f) {
    const Eigen::Vector3d walk = at + Eigen::Vector3d(0.05 * f, 0, 0);
    truth.push_back({f, 0, 0, walk + Eigen::Vector3d(0.1, 0, 0.91 * height)});   // nose
    truth.push_back({f, 0, 1, walk + Eigen::Vector3d(0, 0, 0.82 * height)});     // neck
    truth.push_back({f, 0, 8, walk + Eigen::Vector3d(0, 0, 0.53 * height)});     // mid-hip
    truth.push_back({f, 0, 11, walk + Eigen::Vector3d(0, -0.1, 0.039 * height)});  // ankles
    truth.push_back({f, 0, 14, walk + Eigen::Vector3d(0, 0.1, 0.039 * height)});
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(4, -2, 7);
  std::vector<FramePoint> reconstruction = truth;
  for (FramePoint& p : reconstruction) p.position = R * p.position / 3.0 + t;
  const Eigen::Vector3d forward = R * Eigen::Vector3d::UnitX();
  const WorldFrame w = WorldFrameFromPeople(reconstruction, height, forward);
  EXPECT_NEAR(w.scale, 3.0, 0.03);
  for (size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector3d x = w.scale * w.rotation * reconstruction[i].position + w.translation;
    EXPECT_NEAR(x.z(), truth[i].position.z(), 0.02) << i;  // heights, floor at 0
  }
  // Up is z, and `forward` (the truth's x) is x again.
  EXPECT_NEAR((w.rotation * R * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-9);
  EXPECT_NEAR((w.rotation * forward).x(), 1.0, 1e-9);
}

TEST(UnitWorldFrame, WithoutWholePeopleItSaysSo) {
  EXPECT_THROW(WorldFrameFromPeople({{0, 0, 0, Eigen::Vector3d::Zero()}}, 1.7, Eigen::Vector3d::UnitX()),
               std::invalid_argument);
  EXPECT_THROW(WorldFrameFromPeople({{0, 0, 1, Eigen::Vector3d::UnitZ()}, {0, 0, 8, Eigen::Vector3d::Zero()}}, 1.7,
                                    Eigen::Vector3d::UnitX()),
               std::invalid_argument);
}

// A second person seen only from the neck up, 2 m away: their neck is not paired with the
// first person's hip, so up stays up.
TEST(UnitWorldFrame, PeopleInOneFrameAreNotMixed) {
  const double height = 1.75;
  std::vector<FramePoint> points;
  for (int f = 0; f < 20; ++f) {
    const Eigen::Vector3d walk(0.05 * f, 0, 0);
    points.push_back({f, 0, 0, walk + Eigen::Vector3d(0.1, 0, 0.91 * height)});
    points.push_back({f, 0, 1, walk + Eigen::Vector3d(0, 0, 0.82 * height)});
    points.push_back({f, 0, 8, walk + Eigen::Vector3d(0, 0, 0.53 * height)});
    points.push_back({f, 0, 11, walk + Eigen::Vector3d(0, -0.1, 0.039 * height)});
    points.push_back({f, 1, 1, walk + Eigen::Vector3d(0, 2.0, 0.82 * height)});
  }
  const WorldFrame w = WorldFrameFromPeople(points, height, Eigen::Vector3d::UnitX());
  EXPECT_NEAR((w.rotation * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-9);
  EXPECT_NEAR(w.scale, 1.0, 0.01);
}

}  // namespace
}  // namespace tcap
