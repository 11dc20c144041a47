#include "common/geometry/rotation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(Rotation, AxisAngleToMatrixMatchesKnownRotations) {
  EXPECT_TRUE(AxisAngleToMatrix(Eigen::Vector3d::Zero()).isApprox(Eigen::Matrix3d::Identity()));
  // A quarter turn about z takes x to y.
  const Eigen::Matrix3d quarter = AxisAngleToMatrix({0, 0, M_PI / 2});
  EXPECT_TRUE((quarter * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_NEAR(quarter.determinant(), 1.0, 1e-12);
}

TEST(Rotation, MatrixToAxisAngleInvertsAxisAngleToMatrix) {
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(-1.5, 0.4, 0.1),
                                  Eigen::Vector3d(0, 0, 3.0)}) {
    EXPECT_TRUE(MatrixToAxisAngle(AxisAngleToMatrix(w)).isApprox(w, 1e-10)) << w.transpose();
  }
  EXPECT_LE(MatrixToAxisAngle(AxisAngleToMatrix({0, 0, 2 * M_PI - 0.5})).norm(), M_PI);
}

TEST(Rotation, LeftJacobianLinearisesTheExponential) {
  const Eigen::Vector3d w(0.4, -0.7, 0.2), d(1e-6, -2e-6, 1.5e-6);
  const Eigen::Matrix3d exact = AxisAngleToMatrix(w + d);
  const Eigen::Matrix3d linear = AxisAngleToMatrix(So3LeftJacobian(w) * d) * AxisAngleToMatrix(w);
  EXPECT_LT((exact - linear).norm(), 1e-10);
  // Near zero the series branch applies and gives the identity.
  EXPECT_TRUE(So3LeftJacobian(Eigen::Vector3d::Zero()).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(Rotation, EulerZxyComposesAboutZThenXThenY) {
  // Rz(90 deg) Rx(90 deg): y goes to z (by Rx), then z stays (Rz keeps z).
  const Eigen::Matrix3d r = EulerZxyToMatrix({M_PI / 2, M_PI / 2, 0});
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Ry is applied first to the child's vectors: Ry(90 deg) takes z to x, then Rz(90 deg) x to y.
  const Eigen::Matrix3d s = EulerZxyToMatrix({M_PI / 2, 0, M_PI / 2});
  EXPECT_TRUE((s * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(Rotation, MatrixToEulerZxyInvertsEulerZxyToMatrix) {
  for (const Eigen::Vector3d& zxy : {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(-2.5, 1.2, 3.0),
                                    Eigen::Vector3d(3.1, -1.5, -2.9), Eigen::Vector3d(0, 0, 0)}) {
    EXPECT_TRUE(MatrixToEulerZxy(EulerZxyToMatrix(zxy)).isApprox(zxy, 1e-9)) << zxy.transpose();
  }
}

TEST(Rotation, MatrixToEulerZxyHandlesGimbalLock) {
  const Eigen::Matrix3d r = EulerZxyToMatrix({0.7, M_PI / 2, 0.2});  // only z + y is defined
  const Eigen::Vector3d zxy = MatrixToEulerZxy(r);
  EXPECT_NEAR(zxy[1], M_PI / 2, 1e-9);
  EXPECT_TRUE(EulerZxyToMatrix(zxy).isApprox(r, 1e-9));
}

TEST(Rotation, MatrixToEulerZxyTakesTheTurnNearestTheGivenAngles) {
  // A z angle just past pi comes back near the previous frame's 3.1, not near -3.1.
  const Eigen::Vector3d zxy = MatrixToEulerZxy(EulerZxyToMatrix({3.2, 0.1, -3.2}), {3.1, 0.0, -3.1});
  EXPECT_NEAR(zxy[0], 3.2, 1e-9);
  EXPECT_NEAR(zxy[2], -3.2, 1e-9);
  EXPECT_NEAR(MatrixToEulerZxy(EulerZxyToMatrix({3.2, 0.1, 0}))[0], 3.2 - 2 * M_PI, 1e-9);
}

}  // namespace
}  // namespace tcap
