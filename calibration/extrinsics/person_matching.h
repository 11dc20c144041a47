#pragma once
/// @file Keypoint tracks for a rig that films several people at once: each view's keypoints
/// are parsed into 2D people (PAFs), and the people of a camera pair are matched by RANSAC
/// over whole-person correspondences under an unknown essential matrix, so a joint is only
/// ever paired with the same person's joint in the other camera.

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// One joint at one frame (one person's), and the cameras that saw it: one 3D point those
/// cameras share.
struct KeypointTrack {
  int frame = 0;
  int person = 0;  ///< who, within the frame (the hub camera's 2D person, or a tracked id)
  int joint = 0;
  std::vector<int> cameras;             ///< rig indices, ascending
  std::vector<Eigen::Vector2d> pixels;  ///< measured (distorted) pixel per entry of `cameras`
};

/// Undistorted normalised image coordinates (K^-1 x) of a measured pixel.
Eigen::Vector2d NormalizedImagePoint(const Camera& camera, const Eigen::Vector2d& pixel);

/// Options of BuildPersonTracks.
struct PersonMatchOptions {
  double min_score = 0.5;      ///< keypoint score to be used
  int min_joints = 8;          ///< joints two 2D people must share to be a candidate match
  int min_inliers = 6;         ///< epipolar inliers that make a match
  double inlier_px = 6.0;      ///< Sampson distance of an inlier (pixels)
  int iterations = 400;        ///< RANSAC samples (pairs of person matches) per camera pair, at most
  int patience = 150;          ///< samples in a row without a better model that end the search
  unsigned seed = 1;           ///< RANSAC's random generator (results are reproducible)
};

/// Tracks keyed by (frame, 2D person of the hub camera, joint): the hub is the camera whose
/// pairs hold the most candidate matches; every other camera adds the joints of the person
/// RANSAC matched to the hub's, where they satisfy that pair's epipolar geometry.
/// `intrinsics` give K and distortion (poses unused); `streams[c][k]` is camera c's frame k
/// of a synchronised recording, BODY_25 with PAFs.
std::vector<KeypointTrack> BuildPersonTracks(const std::vector<Camera>& intrinsics,
                                             const std::vector<std::vector<ViewDetections>>& streams,
                                             const PersonMatchOptions& options = {});

}  // namespace tcap
