#pragma once
/// @file Camera poses of a rig from a calibration board (checkerboard or ChArUco) filmed by
/// pairs of cameras at the same instants: each view gives cam_from_board by planar PnP
/// (IPPE, Collins & Bartoli, IJCV 2014, OpenCV calib3d), the views of one capture give the
/// cameras' relative poses, chained by a pose graph (ChainCameraPoses), then the cameras and
/// every capture's board pose are refined in the rig bundle adjustment (AdjustBundle, the
/// corners rigid on their board, whose known size keeps the metres).

#include <optional>
#include <string>
#include <vector>

#include "calibration/board/board.h"
#include "common/geometry/camera.h"

namespace tcap {

/// Options of CalibrateExtrinsicsFromBoard.
struct BoardExtrinsicsOptions {
  /// A view whose PnP reprojection RMS exceeds this (pixels) is left out: a misdetected or
  /// bent board, or intrinsics that do not fit.
  double max_view_rms_px = 2.0;
  /// Agreement of two captures' relative poses in the pose graph (PoseGraphOptions).
  double max_rotation_deg = 2.0;
  double max_translation_m = 0.03;
  /// Huber scale of the bundle adjustment (pixels); board corners are sub-pixel, so small.
  double loss_px = 1.0;
  /// Observations worse than this after a first adjustment are dropped (pixels).
  double reject_px = 3.0;
  /// Refine each camera's focal length (fx and fy together) in the bundle adjustment too;
  /// the principal point and distortion stay as given. Off: the intrinsics are kept.
  bool refine_focal = false;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// One synchronised capture: the board as each camera saw it (nullopt: not found).
using BoardCapture = std::vector<std::optional<BoardView>>;

/// Result: the cameras with their new poses and how well each is supported.
struct BoardExtrinsics {
  /// Input intrinsics, poses in the board's world: the board of the first capture that two
  /// cameras saw, origin at its first corner, x along its rows, z out of its printed face
  /// (up when it lies face up on the floor).
  std::vector<Camera> cameras;
  std::vector<double> rms_px;      ///< per camera: reprojection RMS of its kept corners
  std::vector<int> views;          ///< per camera: captures whose board it saw and kept
  std::vector<int> rejected_views; ///< per camera: views left out (PnP RMS over max_view_rms_px)
  std::vector<int> observations;   ///< per camera: corners in the final adjustment
  std::vector<int> rejected;       ///< per camera: corners dropped as outliers
  std::vector<int> parent;         ///< per camera: the camera it was chained from (-1: the reference)
  std::vector<int> support;        ///< per camera: captures on that pose-graph edge
  int captures = 0;                ///< captures seen by two or more cameras
  int world_capture = -1;          ///< the capture whose board is the world
};

/// Poses every camera of `intrinsics` (K, distortion and size kept, poses ignored) from
/// `captures[k][c]`, camera c's view of the board in capture k.
/// @throws std::invalid_argument for invalid options or ragged captures, and naming the
///         cameras that never saw the board together with a posed camera (and the fix).
BoardExtrinsics CalibrateExtrinsicsFromBoard(const std::vector<Camera>& intrinsics,
                                             const std::vector<BoardCapture>& captures, const BoardSpec& board,
                                             const BoardExtrinsicsOptions& options = {});

}  // namespace tcap
