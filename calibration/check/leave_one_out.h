#pragma once
/// @file Per-camera reprojection residuals of one frame that a camera's own error cannot
/// hide: each keypoint is triangulated from the other views only (leave one camera out)
/// and compared with the camera's detection.

#include <Eigen/Core>
#include <vector>

#include "calibration/check/check_options.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// The residuals of one frame. For every person of `people` (the fused 3D result of the
/// frame), joint and view, the view's candidate of that joint is matched to the person's
/// projected joint (fusion/quality's greedy one-to-one gate match, gate from `options`);
/// matches scoring below options.min_score are dropped. A keypoint matched in at least
/// options.min_views views is then, for each of those views c, triangulated from the
/// others (robustly, common/geometry/triangulation.h) and projected into c: the distance
/// to c's detection is one residual of camera c, kept as the vector detection minus
/// projection (pixels).
///
/// Why match to the fused people rather than use fusion's own association: the association
/// keeps only the views its robust triangulation accepted, so the detections of a camera
/// that moved by more than its outlier threshold would vanish instead of showing a large
/// error. The fused person is triangulated mostly from the consistent views, and its gate
/// is wide enough to find the moved camera's detection; the fused point only picks the
/// detection, the residual itself never uses camera c's calibration twice.
///
/// Cameras marked in `untrusted` (empty: none) still get their residuals, but their
/// detections never help triangulate another camera's point: a camera known to have moved
/// would spread its error into the residuals of the cameras it shares people with.
///
/// Returns one list per camera (rig order), empty where the camera measured nothing.
/// @throws std::invalid_argument when `views` or a non-empty `untrusted` is not one entry
/// per camera, when views or people differ in joint count, or for invalid options.
std::vector<std::vector<Eigen::Vector2d>> LeaveOneOutResiduals(const std::vector<Camera>& cameras,
                                                               const FrameDetections& views,
                                                               const std::vector<Skeleton3D>& people,
                                                               const CalibrationCheckOptions& options = {},
                                                               const std::vector<bool>& untrusted = {});

}  // namespace tcap
