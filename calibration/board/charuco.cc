// ChArUco boards through the aruco module of opencv_contrib (declared in board.h).
#include <fmt/format.h>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <set>
#include <stdexcept>

#include "calibration/board/board.h"

namespace tcap::detail {
namespace {

/// OpenCV's predefined dictionary of that name ("DICT_5X5_100").
cv::Ptr<cv::aruco::Dictionary> Dictionary(const std::string& name) {
  if (name == "DICT_ARUCO_ORIGINAL") return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_ARUCO_ORIGINAL);
  // DICT_4X4_50 .. DICT_7X7_1000 are numbered by bits (4-7), then size (50, 100, 250, 1000).
  static const int kSizes[] = {50, 100, 250, 1000};
  for (int bits = 4; bits <= 7; ++bits)
    for (int s = 0; s < 4; ++s)
      if (name == fmt::format("DICT_{}X{}_{}", bits, bits, kSizes[s]))
        return cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(4 * (bits - 4) + s));
  throw std::invalid_argument("ChArUco dictionary \"" + name +
                              "\" is not one of OpenCV's: DICT_4X4_50, DICT_4X4_100, ..., DICT_7X7_1000, "
                              "DICT_ARUCO_ORIGINAL (the one the board was printed with)");
}

cv::Ptr<cv::aruco::CharucoBoard> Board(const BoardSpec& spec) {
  return cv::aruco::CharucoBoard::create(spec.columns + 1, spec.rows + 1, static_cast<float>(spec.square),
                                         static_cast<float>(spec.marker), Dictionary(spec.dictionary));
}

/// Whether the corners span a plane: two rows and two columns at least.
bool SpansAPlane(const std::vector<int>& ids, int columns) {
  std::set<int> rows, cols;
  for (int id : ids) {
    rows.insert(id / columns);
    cols.insert(id % columns);
  }
  return rows.size() >= 2 && cols.size() >= 2;
}

}  // namespace

std::vector<cv::Point3f> CharucoObjectPoints(const BoardSpec& board) { return Board(board)->chessboardCorners; }

cv::Mat DrawCharuco(const BoardSpec& spec, int square_px, int margin_px) {
  const cv::Size size((spec.columns + 1) * square_px + 2 * margin_px, (spec.rows + 1) * square_px + 2 * margin_px);
  cv::Mat image;
  Board(spec)->draw(size, image, margin_px, 1);
  return image;
}

std::optional<BoardView> FindCharuco(const cv::Mat& gray, const BoardSpec& spec, int min_corners) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = Board(spec);
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  cv::aruco::detectMarkers(gray, board->dictionary, marker_corners, marker_ids, parameters, rejected);
  if (marker_ids.empty()) return std::nullopt;
  // Markers missed at first are looked for where the board says they must be.
  cv::aruco::refineDetectedMarkers(gray, board, marker_corners, marker_ids, rejected);
  BoardView view;
  // Without intrinsics the corners come from each marker's local homography, then sub-pixel.
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, board, view.corners, view.ids);
  if (static_cast<int>(view.ids.size()) < min_corners || !SpansAPlane(view.ids, spec.columns)) return std::nullopt;
  view.square_px = view.MeanSquarePx(spec);
  return view;
}

}  // namespace tcap::detail
