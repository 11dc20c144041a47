#pragma once
/// @file Anatomical limits of single-axis joints (knees, elbows, fingers) as bounds on
/// their axis-angle components in the SMPL-X model frame (x left, y up, z forward, T-pose
/// rest): near a rest pose the components act like Euler angles about the model axes.
/// Ranges follow standard clinical range-of-motion tables (knee flexion 0-150 deg,
/// elbow flexion 0-150 deg, finger flexion 0-110 deg), widened a little so that fitting
/// is never stopped short of a real pose.

#include <Eigen/Core>
#include <vector>

namespace tcap {

/// Bounds (rad) on the three axis-angle components of one joint.
struct JointLimit {
  int joint = 0;
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
};

/// The limited joints: both knees, both elbows and the 24 non-thumb finger joints.
const std::vector<JointLimit>& AnatomicalJointLimits();

}  // namespace tcap
