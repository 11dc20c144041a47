#pragma once
/// @file Arm inverse kinematics on the body model for the synthetic world's gestures:
/// turns the shoulder (3 DOF) and bends the elbow (its flexion axis only) so that the
/// wrist reaches a world point, by damped Gauss-Newton on the model's analytic Jacobian.

#include <Eigen/Core>

#include "common/body_model/body_model.h"

namespace tcap {

/// Moves the wrist of the left (`left` true) or right arm of `params` towards `target`
/// (world, m). The result stays near the starting arm pose where the target leaves
/// freedom (the damping), and the elbow bends only forwards. Returns the remaining
/// wrist distance to the target (m): > 0 when it is out of reach.
double ReachWithArm(const BodyModel& model, bool left, const Eigen::Vector3d& target, BodyModelParams* params,
                    int iterations = 15);

}  // namespace tcap
