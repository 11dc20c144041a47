#include "common/geometry/rotation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace tcap {

Eigen::Matrix3d AxisAngleToMatrix(const Eigen::Vector3d& axis_angle) {
  const double angle = axis_angle.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
}

Eigen::Vector3d MatrixToAxisAngle(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d EulerZxyToMatrix(const Eigen::Vector3d& zxy) {
  return (Eigen::AngleAxisd(zxy[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(zxy[1], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(zxy[2], Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Vector3d MatrixToEulerZxy(const Eigen::Matrix3d& r, const Eigen::Vector3d& near) {
  // Rz(a) Rx(b) Ry(c) has row 2 = (-cos b sin c, sin b, cos b cos c) and column 1 =
  // (-sin a cos b, cos a cos b, sin b).
  const double b = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  double a = 0.0, c = 0.0;
  if (std::abs(r(2, 1)) < 1.0 - 1e-12) {
    a = std::atan2(-r(0, 1), r(1, 1));
    c = std::atan2(-r(2, 0), r(2, 2));
  } else {
    a = std::atan2(r(1, 0), r(0, 0));  // c = 0: the first column is (cos a, sin a, 0)
  }
  const auto nearest = [](double angle, double target) {
    return angle + 2.0 * M_PI * std::round((target - angle) / (2.0 * M_PI));
  };
  return {nearest(a, near[0]), b, nearest(c, near[2])};
}

Eigen::Matrix3d So3LeftJacobian(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  if (theta2 < 1e-10) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(theta)) / theta2 * W +
         (theta - std::sin(theta)) / (theta2 * theta) * W * W;
}

}  // namespace tcap
