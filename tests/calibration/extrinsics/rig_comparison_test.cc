#include "calibration/extrinsics/rig_comparison.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

/// `rig` moved into another world by x_new = s R x + t (each camera's view unchanged).
std::vector<Camera> Moved(const std::vector<Camera>& rig, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  std::vector<Camera> out;
  for (const Camera& c : rig) {
    Eigen::Matrix<double, 3, 4> Rt;
    const Eigen::Matrix3d Rc = c.R() * R.transpose();
    Rt << Rc, s * c.t() - Rc * t;
    out.emplace_back(c.name(), c.K(), Rt, c.width(), c.height(), c.distortion());
  }
  return out;
}

TEST(UnitRigComparison, ASimilarityCopyHasNoErrorAndAlignsBack) {
  const std::vector<Camera> truth = unit::Rig(5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const std::vector<Camera> moved = Moved(truth, 0.4, R, Eigen::Vector3d(3, -1, 2));
  const RigComparison cmp = CompareRigs(moved, truth);
  EXPECT_NEAR(cmp.scale, 1 / 0.4, 1e-9);
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 1e-6);
    EXPECT_LT(cmp.centre_m[c], 1e-9);
  }
  const std::vector<Camera> back = AlignRig(moved, truth);
  for (size_t c = 0; c < truth.size(); ++c) EXPECT_LT((back[c].cam_from_world() - truth[c].cam_from_world()).norm(), 1e-9);
}

TEST(UnitRigComparison, OneCameraOffShowsInItsErrors) {
  const std::vector<Camera> truth = unit::Rig(6);
  std::vector<Camera> estimate = truth;
  const Camera& c = truth[2];
  Eigen::Matrix<double, 3, 4> Rt;
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(2.0 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * c.R();
  Rt << turned, -turned * (c.center() + Eigen::Vector3d(0.1, 0, 0));  // 2 deg and 10 cm off
  estimate[2] = Camera(c.name(), c.K(), Rt, c.width(), c.height());
  const RigComparison cmp = CompareRigs(estimate, truth);
  EXPECT_NEAR(cmp.rotation_deg[2], 2.0, 0.3);
  EXPECT_GT(cmp.centre_m[2], 0.06);  // the similarity spreads part of it over the others
  EXPECT_LT(cmp.centre_m[0], 0.04);
  EXPECT_THROW(CompareRigs({truth[0], truth[1]}, {truth[0], truth[1]}), std::invalid_argument);
}

TEST(UnitRigComparison, ARigIsScaledToAMeasuredDistance) {
  const std::vector<Camera> rig = unit::Rig(4);
  const double now = (rig[0].center() - rig[2].center()).norm();
  double scale = 0;
  const std::vector<Camera> scaled = ScaleRigToDistance(rig, "0", "2", 3.0, &scale);
  EXPECT_NEAR(scale, 3.0 / now, 1e-12);
  EXPECT_NEAR((scaled[0].center() - scaled[2].center()).norm(), 3.0, 1e-9);
  EXPECT_NEAR(scaled[1].center().z(), scale * rig[1].center().z(), 1e-9);  // about the world origin
  EXPECT_NE(unit::InvalidArgumentMessage([&] { ScaleRigToDistance(rig, "0", "cam9", 3.0); }).find("\"cam9\" is not"),
            std::string::npos);
  EXPECT_FALSE(unit::InvalidArgumentMessage([&] { ScaleRigToDistance(rig, "0", "1", 0.0); }).empty());
}

}  // namespace
}  // namespace tcap
