#pragma once
/// @file A camera's intrinsics (K and lens distortion) from photos or video frames of a
/// checkerboard or ChArUco board (Zhang, "A flexible new technique for camera calibration", PAMI 2000, as
/// OpenCV's calibrateCamera implements it), with the views that would spoil it left out.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/board/board.h"

namespace tcap {

/// Options of CalibrateIntrinsics.
struct IntrinsicOptions {
  /// Usable board views needed: fewer cannot separate focal length, principal point and
  /// distortion.
  int min_views = 4;
  /// Edge width at the corners, as a fraction of a square's side (BoardView::RelativeBlur),
  /// above which a view is too blurred to trust. Sharp photos measure 3-6 %; motion or
  /// focus blur 10 % and more.
  double max_relative_blur = 0.1;
  /// A view whose reprojection RMS exceeds this many times the median (and 1 px) is left
  /// out and the camera calibrated again without it (a board bent, moved or misdetected).
  double outlier_factor = 3.0;
  /// Fit k3 too: off by default, since a few views of a board rarely constrain it and an
  /// unconstrained k3 bends the image edges.
  bool fit_k3 = false;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// One photo or frame: its name, size, and the board found in it (nullopt: not found).
struct BoardObservation {
  std::string name;
  cv::Size size;
  std::optional<BoardView> board;
};

/// What happened to one observation.
struct ViewReport {
  std::string name;
  bool used = false;
  std::string rejected;  ///< why it was left out (empty when used)
  double rms_px = 0;     ///< its reprojection RMS in the final calibration (used views)
};

/// The calibrated intrinsics.
struct IntrinsicResult {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::vector<double> distortion;  ///< k1, k2, p1, p2, k3
  cv::Size size;
  double rms_px = 0;  ///< reprojection RMS over the used views' corners
  std::vector<ViewReport> views;  ///< one per observation, in input order
  std::vector<BoardView> used_views;  ///< the used views' boards (coverage)
};

/// Calibrates from `observations`: views without the board, too blurred, or of another size
/// than the first usable one are left out with the reason; the rest calibrate the camera,
/// outliers by reprojection are dropped and it is calibrated again.
/// @throws std::invalid_argument for invalid options or fewer than min_views usable views
///         (the message says how many were found and what to do).
IntrinsicResult CalibrateIntrinsics(const std::vector<BoardObservation>& observations, const BoardSpec& board,
                                    const IntrinsicOptions& options = {});

/// Where the used corners fell in the image: each view's corners drawn as dots joined row by
/// row on a dark image of the camera's size, so the user sees the uncovered regions.
cv::Mat CoveragePicture(const IntrinsicResult& result, const BoardSpec& board);

}  // namespace tcap
