#pragma once
/// @file Calibration boards: what the user says they printed ("checkerboard:4x7:0.06") and
/// where the board's inner corners are found in an image (OpenCV calib3d).

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tcap {

/// A checkerboard described by its inner corners (not squares), as OpenCV counts them.
struct BoardSpec {
  int columns = 0;     ///< inner corners along a row
  int rows = 0;        ///< inner corners along a column
  double square = 0;   ///< side of one square (metres)

  /// The corners in the board's own frame (z = 0, metres), row by row as OpenCV orders them.
  std::vector<cv::Point3f> ObjectPoints() const;
  std::string ToString() const;
};

/// Parses "checkerboard:COLSxROWS:SQUARE" (inner corners, square side in metres; "mm" may
/// follow the number for millimetres, e.g. "checkerboard:4x7:60mm").
/// @throws std::invalid_argument quoting the text and the expected form.
BoardSpec ParseBoardSpec(const std::string& text);

/// The board's corners found in one image.
struct BoardView {
  std::vector<cv::Point2f> corners;  ///< sub-pixel, in ObjectPoints() order
  double sharpness_px = 0;           ///< mean edge width at the corners (cv::estimateChessboardSharpness)
  double square_px = 0;              ///< mean distance between neighbouring corners (pixels)
  /// Edge width as a fraction of a square: blur that matters at the board's own scale.
  double RelativeBlur() const { return square_px > 0 ? sharpness_px / square_px : 1.0; }
};

/// Finds the whole board in `image` (any channel count): every inner corner or nothing, so
/// partial and occluded views are rejected here. nullopt when the board is not found.
std::optional<BoardView> FindBoard(const cv::Mat& image, const BoardSpec& board);

}  // namespace tcap
