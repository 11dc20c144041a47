#pragma once
/// @file Rotations as axis-angle vectors (the SMPL-X pose parameters, the cameras' Rodrigues
/// vectors) and matrices.

#include <Eigen/Core>

namespace tcap {

/// Rotation matrix of an axis-angle vector (Rodrigues).
Eigen::Matrix3d AxisAngleToMatrix(const Eigen::Vector3d& axis_angle);
/// Axis-angle vector of a rotation matrix, angle in [0, pi].
Eigen::Vector3d MatrixToAxisAngle(const Eigen::Matrix3d& rotation);
/// Left Jacobian of SO(3) at `axis_angle`: Exp(w + d) ~= Exp(J_l(w) d) Exp(w) for small d.
Eigen::Matrix3d So3LeftJacobian(const Eigen::Vector3d& axis_angle);

}  // namespace tcap
