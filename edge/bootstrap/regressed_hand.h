#pragma once
/// @file Where a regressed hand's keypoints fall in the image: the regression modality of
/// Eq. 2 (S_regr), which has no pixel alignment of its own.

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"

#include <optional>

namespace tcap {

/// The 21 hand keypoints (OpenPose hand order) of a mean-shape hand of `model` with
/// `hand_pose` (45) and camera-frame orientation `orientation`, its wrist placed at
/// `wrist_world` (the body's 3D wrist), projected into `camera`. Keypoints behind the
/// camera come out far outside the image.
Eigen::Matrix2Xd ProjectRegressedHand(const BodyModel& model, const Camera& camera, bool left,
                                      const Eigen::Matrix<double, 45, 1>& hand_pose, const Eigen::Vector3d& orientation,
                                      const Eigen::Vector3d& wrist_world);

/// Sets a hand observation's zeta (Eq. 2: its keypoints against its regression placed at
/// `wrist_world`) and xi (Eq. 3: its wrist keypoint against `body_wrist`, the body
/// detector's associated 2D wrist; 0 without one or without a detected wrist keypoint),
/// both relative to the observation's box diagonal. Needs part, box, keypoints,
/// regressed_pose and regressed_orientation set.
void ScoreHandObservation(const BodyModel& model, const Camera& camera, const Eigen::Vector3d& wrist_world,
                          const std::optional<Eigen::Vector2d>& body_wrist, PartObservation* observation);

}  // namespace tcap
