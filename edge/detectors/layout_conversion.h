#pragma once
/// @file Keypoints of one skeleton layout expressed in another, for detectors whose layout
/// differs from the one the rest of the pipeline needs (MoveNet gives COCO-17; the body
/// model fit, the hand RoIs and the recorded datasets use BODY_25).

#include <Eigen/Core>

namespace tcap {

/// One person's COCO-17 keypoints (3 x 17: x, y, score, Coco17Layout() order) as BODY_25
/// (3 x 25, Body25Layout() order): the 17 shared joints by name; Neck and MidHip, which COCO
/// lacks, at the midpoints of the shoulders and of the hips with the lower of the two scores
/// (OpenPose's neck and mid-hip sit there); the six foot keypoints, which COCO lacks, with
/// score 0 (not detected).
/// @throws std::invalid_argument unless `coco` is 3 x 17.
Eigen::Matrix3Xd Body25FromCoco17(const Eigen::Matrix3Xd& coco);

}  // namespace tcap
