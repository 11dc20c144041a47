#pragma once
/// @file Where in a run of frames a camera's residual shift changed: the frame a flagged
/// camera moved at, finer than its windows.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tcap {

/// One frame's shift of one camera: the per-axis median of its residuals in that frame.
struct FrameShift {
  std::int64_t frame = 0;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
};

/// The first frame of the later part of `shifts` (increasing frames) when it is split where
/// the shifts change: each frame's shift is projected on `direction` (the shift the camera
/// moved to), and the split minimises the summed absolute deviation of both parts from
/// their medians (an L1 change point, robust to the frames whose few residuals are
/// noisy). Returns `fallback` when `shifts` has fewer than 2 frames.
std::int64_t ShiftOnset(const std::vector<FrameShift>& shifts, const Eigen::Vector2d& direction,
                        std::int64_t fallback);

}  // namespace tcap
