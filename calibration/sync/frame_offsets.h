#pragma once
/// @file Frame offsets between the cameras of a calibrated rig from the people it filmed:
/// the detections of two cameras agree in 3D (their rays meet) only at the frame shift that
/// synchronises them, because people move.

#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Options of EstimateFrameOffsets.
struct FrameOffsetOptions {
  /// Largest offset searched between any camera and the first, each way (frames).
  int max_offset = 10;
  /// Detector score a keypoint needs to be used: weak keypoints are often the wrong joint.
  double min_score = 0.5;
  /// Ray-to-ray distance (metres) at which a keypoint pair stops counting as agreement; the
  /// truncation keeps other people's and wrong keypoints from outweighing the right ones.
  double truncate_distance = 0.1;
  /// Keypoint pairs a camera pair needs at a shift for that shift to be scored (fewer: the
  /// cameras barely see the same people then).
  int min_pairs = 200;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// Result of EstimateFrameOffsets, per camera in rig order.
struct FrameOffsets {
  /// Rig frame f is the camera's frame f + offset (>= 0, the smallest is 0): what
  /// `tcap process --offsets` and a cluster config's `offset:` take.
  std::vector<int> offsets;
  /// How clearly the chosen offset stands out of the camera's cost curve against the others,
  /// in [0, 1]: 1 for the curve's only local minimum, else its margin over the next local
  /// minimum relative to the curve's range; 0 for a camera without overlap.
  std::vector<double> confidence;
  /// The camera's agreement cost at its offset (mean truncated ray distance, metres).
  std::vector<double> cost;
  /// Other cameras the camera shares enough keypoints with (0: it was left at offset 0
  /// relative to the first camera, with confidence 0).
  std::vector<int> overlapping_cameras;
};

/// Estimates per-camera frame offsets. `streams[c][k]` is camera c's detections of its own
/// frame k (streams may differ in length). For every camera pair and relative shift s the
/// cost is the mean, over the confident keypoints of one camera, of the ray distance to the
/// nearest confident keypoint of the same joint in the other camera s frames later,
/// truncated at truncate_distance. Offsets relative to the first camera are initialised from
/// its pairwise costs and refined by coordinate descent on the sum over all pairs.
/// @throws std::invalid_argument for invalid options, fewer than 2 cameras, or a stream
///         count that differs from the camera count.
FrameOffsets EstimateFrameOffsets(const std::vector<Camera>& cameras,
                                  const std::vector<std::vector<ViewDetections>>& streams,
                                  const FrameOffsetOptions& options = {});

}  // namespace tcap
