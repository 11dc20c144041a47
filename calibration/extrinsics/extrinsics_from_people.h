#pragma once
/// @file Camera poses of a rig from the people it filmed, no board: body keypoints seen by
/// several cameras at the same instant are the calibration points, paired person to person
/// (BuildPersonTracks). Incremental structure from motion (Schönberger & Frahm,
/// "Structure-from-Motion Revisited", CVPR 2016, in its simplest form): the pair sharing the
/// most keypoints is posed from its essential matrix (Nistér's five-point solver in RANSAC,
/// OpenCV calib3d), further cameras by PnP RANSAC against the points triangulated so far,
/// then a robust bundle adjustment of all poses and points (Ceres); metric scale, up and
/// floor from the standing people; then the 4D association under that rig gives the people's
/// joints across views and time, adjusted once more.

#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Options of CalibrateExtrinsicsFromPeople.
struct PeopleExtrinsicsOptions {
  /// Detector score a keypoint needs (BuildPersonTracks).
  double min_score = 0.6;
  /// Keypoints two cameras must share to be posed relative to each other.
  int min_shared = 50;
  /// RANSAC inlier threshold of the essential matrix and PnP (pixels).
  double ransac_px = 6.0;
  /// Huber scale of the bundle adjustment (pixels).
  double loss_px = 3.0;
  /// Observations worse than this after a first adjustment are dropped before the last one
  /// (pixels): another person's joint, a left/right swap.
  double reject_px = 15.0;
  /// Height of the filmed people (metres) for the metric scale: their standing nose is
  /// taken to be 0.871 of it above their ankles, which are 0.039 of it above the floor
  /// (WorldFrameFromPeople). A 3 % error in it is a 3 % error in every distance.
  double person_height = 1.70;
  /// A second pass: the 4D association (fusion/association) runs under the first rig, and
  /// the joints it gives each tracked person are adjusted again. It pairs keypoints through
  /// the people's motion rather than frame by frame, so it keeps more and mismatches fewer.
  bool refine_with_association = true;
  /// Refine each camera's focal length (fx and fy together) in the bundle adjustments too,
  /// for intrinsics that are only roughly known (a phone's nominal focal length); the
  /// principal point and distortion stay as given. Off: the intrinsics are kept.
  bool refine_focal = false;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// Result: the cameras with their new poses, and how well each is supported.
struct PeopleExtrinsics {
  std::vector<Camera> cameras;       ///< input intrinsics (focal refined with refine_focal), poses in a z-up, floor-at-0 world
  std::vector<double> rms_px;        ///< per camera: reprojection RMS of its kept keypoints
  std::vector<int> observations;     ///< per camera: keypoints kept
  std::vector<int> rejected;         ///< per camera: keypoints dropped as outliers
  int points = 0;                    ///< 3D keypoints in the final adjustment
  double scale = 1.0;                ///< metres per unit of the first pair's baseline
};

/// Poses every camera of `intrinsics` (their K, distortion and size are kept; their poses
/// are ignored) from `streams[c][k]`, camera c's detections of frame k of a synchronised
/// recording (BODY_25 layout: the world frame uses the nose, neck, mid-hip and ankles).
/// @throws std::invalid_argument for invalid options or input, and naming the camera when a
///         camera shares too few keypoints with the posed ones (say which to check).
PeopleExtrinsics CalibrateExtrinsicsFromPeople(const std::vector<Camera>& intrinsics,
                                               const std::vector<std::vector<ViewDetections>>& streams,
                                               const PeopleExtrinsicsOptions& options = {});

}  // namespace tcap
