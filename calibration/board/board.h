#pragma once
/// @file Calibration boards: what the user says they printed ("checkerboard:4x7:0.06",
/// "charuco:5x7:0.04:0.03:DICT_4X4_50") and where the board's corners are found in an image
/// (OpenCV calib3d for checkerboards, the aruco module of opencv_contrib for ChArUco).

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tcap {

/// The printed pattern.
enum class BoardKind {
  kCheckerboard,  ///< black and white squares; found only whole
  kCharuco,       ///< a checkerboard with ArUco markers in its white squares; found in part
};

/// A calibration board. Its corners are the inner corners of the squares, counted row by row;
/// `columns` x `rows` of them (a ChArUco board of 5 x 7 squares has 4 x 6).
struct BoardSpec {
  BoardKind kind = BoardKind::kCheckerboard;
  int columns = 0;     ///< inner corners along a row
  int rows = 0;        ///< inner corners along a column
  double square = 0;   ///< side of one square (metres)
  double marker = 0;   ///< ChArUco: side of one marker (metres)
  std::string dictionary;  ///< ChArUco: OpenCV's predefined dictionary, e.g. "DICT_4X4_50"

  /// Every corner in the board's own frame (z = 0, metres), indexed by corner id (row by row,
  /// as OpenCV numbers them); BoardView::ids index it.
  std::vector<cv::Point3f> ObjectPoints() const;
  /// columns * rows.
  int CornerCount() const { return columns * rows; }
  std::string ToString() const;
};

/// Parses "checkerboard:COLSxROWS:SQUARE" (inner corners, as OpenCV's findChessboardCorners
/// counts them) or "charuco:SQUARESXxSQUARESY:SQUARE:MARKER[:DICT]" (squares, as OpenCV's
/// CharucoBoard counts them; DICT one of OpenCV's DICT_{4..7}X{4..7}_{50,100,250,1000} or
/// DICT_ARUCO_ORIGINAL, default DICT_4X4_50). Lengths in metres; "mm" may follow a number for
/// millimetres, e.g. "checkerboard:4x7:60mm".
/// @throws std::invalid_argument quoting the text and the expected form.
BoardSpec ParseBoardSpec(const std::string& text);

/// The board's corners found in one image.
struct BoardView {
  std::vector<cv::Point2f> corners;  ///< sub-pixel image positions
  std::vector<int> ids;              ///< each corner's id (index into BoardSpec::ObjectPoints())
  /// Mean edge width at the corners (cv::estimateChessboardSharpness; checkerboards only,
  /// 0 for ChArUco, whose markers stop decoding before blur spoils the corners).
  double sharpness_px = 0;
  double square_px = 0;              ///< mean distance between neighbouring corners (pixels)
  /// Edge width as a fraction of a square: blur that matters at the board's own scale
  /// (0 where the edge width is not measured).
  double RelativeBlur() const { return square_px > 0 ? sharpness_px / square_px : 1.0; }
  /// The found corners' board coordinates, in `corners` order.
  std::vector<cv::Point3f> ObjectPoints(const BoardSpec& board) const;
  /// Pairs of indices into `corners` of found corners that are neighbours along a board row.
  std::vector<std::pair<int, int>> RowNeighbours(const BoardSpec& board) const;
  /// The mean image distance between row neighbours (pixels; 0 when there are none).
  double MeanSquarePx(const BoardSpec& board) const;
};

/// Finds the board in `image` (any channel count). A checkerboard is found whole or not at
/// all, so partial and occluded views are rejected here; a ChArUco board is found in part,
/// from `min_charuco_corners` corners spanning two rows and two columns (a plane, not a line).
/// nullopt when the board is not found.
std::optional<BoardView> FindBoard(const cv::Mat& image, const BoardSpec& board, int min_charuco_corners = 6);

/// The board as it is printed: white margin `margin_px` wide around squares `square_px`
/// wide (the top-left square black), 8-bit grey.
/// @throws std::invalid_argument for square_px < 8 or margin_px < 0.
cv::Mat DrawBoard(const BoardSpec& board, int square_px, int margin_px);

namespace detail {
/// DrawBoard for ChArUco boards (charuco.cc).
cv::Mat DrawCharuco(const BoardSpec& board, int square_px, int margin_px);
/// FindBoard for ChArUco boards (charuco.cc); `gray` is single-channel.
std::optional<BoardView> FindCharuco(const cv::Mat& gray, const BoardSpec& board, int min_corners);
/// ObjectPoints of a ChArUco board, as OpenCV's CharucoBoard places them (charuco.cc).
std::vector<cv::Point3f> CharucoObjectPoints(const BoardSpec& board);
}  // namespace detail

}  // namespace tcap
