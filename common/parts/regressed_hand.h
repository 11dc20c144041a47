#pragma once
/// @file Where a regressed hand's keypoints fall in the image: the regression modality of
/// Eq. 2 (S_regr), which has no pixel alignment of its own.

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"

namespace tcap {

/// The 21 hand keypoints (OpenPose hand order) of a mean-shape hand of `model` with
/// `hand_pose` (45) and camera-frame orientation `orientation`, its wrist placed at
/// `wrist_world` (the body's 3D wrist), projected into `camera`. Keypoints behind the
/// camera come out far outside the image.
Eigen::Matrix2Xd ProjectRegressedHand(const BodyModel& model, const Camera& camera, bool left,
                                      const Eigen::Matrix<double, 45, 1>& hand_pose, const Eigen::Vector3d& orientation,
                                      const Eigen::Vector3d& wrist_world);

}  // namespace tcap
