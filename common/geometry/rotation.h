#pragma once
/// @file Rotations as axis-angle vectors (the SMPL-X pose parameters, the cameras' Rodrigues
/// vectors) and matrices.

#include <Eigen/Core>

namespace tcap {

/// Rotation matrix of an axis-angle vector (Rodrigues).
Eigen::Matrix3d AxisAngleToMatrix(const Eigen::Vector3d& axis_angle);
/// Axis-angle vector of a rotation matrix, angle in [0, pi].
Eigen::Vector3d MatrixToAxisAngle(const Eigen::Matrix3d& rotation);
/// Rotation R = Rz(z) Rx(x) Ry(y) of Euler angles (rad) given as (z, x, y): BVH's
/// "Zrotation Xrotation Yrotation" channels, each a rotation about the parent frame's axis
/// after the ones before it (v_parent = R v_child).
Eigen::Matrix3d EulerZxyToMatrix(const Eigen::Vector3d& zxy);
/// The (z, x, y) angles of `rotation` for EulerZxyToMatrix, x in [-pi/2, pi/2], z and y in
/// (-pi, pi]; at x = +-pi/2 (gimbal lock) y is 0. Of the 2 pi turns of z and y, the ones
/// nearest `near` (e.g. the previous frame's angles) are taken, so curves of successive
/// frames do not jump by 2 pi.
Eigen::Vector3d MatrixToEulerZxy(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& near = Eigen::Vector3d::Zero());
/// Left Jacobian of SO(3) at `axis_angle`: Exp(w + d) ~= Exp(J_l(w) d) Exp(w) for small d.
Eigen::Matrix3d So3LeftJacobian(const Eigen::Vector3d& axis_angle);

}  // namespace tcap
