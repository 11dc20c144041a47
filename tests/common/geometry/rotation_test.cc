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
  for (const Eigen::Vector3d w : {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(-1.5, 0.4, 0.1),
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

}  // namespace
}  // namespace tcap
