#pragma once
/// @file Body keypoints as calibration points: a joint at one instant, seen unambiguously by
/// several cameras of a synchronised rig, is one 3D point those cameras share.

#include <Eigen/Core>
#include <vector>

#include "common/skeleton/detections.h"

namespace tcap {

/// One joint at one frame and the cameras that saw it without doubt.
struct KeypointTrack {
  int frame = 0;
  int joint = 0;
  std::vector<int> cameras;             ///< rig indices, ascending
  std::vector<Eigen::Vector2d> pixels;  ///< measured (distorted) pixel per entry of `cameras`
};

/// The joints of every frame that two or more cameras saw unambiguously: one candidate of
/// the joint with score >= min_score and no other candidate scoring half as much (with two
/// people in view, which of them a lone confident wrist is cannot be known, so an ambiguous
/// joint is left out; a wrong pairing that survives is an outlier for RANSAC and the robust
/// bundle adjustment). `streams[c][k]` is camera c's frame k; streams must be synchronised
/// (frames past the shortest stream are ignored).
std::vector<KeypointTrack> BuildKeypointTracks(const std::vector<std::vector<ViewDetections>>& streams,
                                               double min_score);

}  // namespace tcap
