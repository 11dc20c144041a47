#include "calibration/intrinsics/board.h"

#include <fmt/format.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <stdexcept>

namespace tcap {

std::vector<cv::Point3f> BoardSpec::ObjectPoints() const {
  std::vector<cv::Point3f> points;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      points.emplace_back(static_cast<float>(c * square), static_cast<float>(r * square), 0.0f);
  return points;
}

std::string BoardSpec::ToString() const { return fmt::format("checkerboard:{}x{}:{:g}", columns, rows, square); }

BoardSpec ParseBoardSpec(const std::string& text) {
  static const std::regex form(R"(checkerboard:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm|m)?)", std::regex::icase);
  std::smatch m;
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("board \"" + text + "\": " + why +
                                 " (expected checkerboard:COLSxROWS:SQUARE, inner corners and the square side in "
                                 "metres, e.g. checkerboard:4x7:0.06 or checkerboard:4x7:60mm)");
  };
  if (!std::regex_match(text, m, form)) throw fail("not understood");
  BoardSpec board;
  board.columns = std::stoi(m[1]);
  board.rows = std::stoi(m[2]);
  board.square = std::stod(m[3]) * (m[4].matched && (m[4] == "mm" || m[4] == "MM") ? 0.001 : 1.0);
  if (board.columns < 2 || board.rows < 2) throw fail("a board needs at least 2 x 2 inner corners");
  if (board.columns == board.rows) throw fail("a square board's corners are ambiguous under rotation; use COLS != ROWS");
  if (board.square <= 0) throw fail("the square side must be > 0");
  return board;
}

std::optional<BoardView> FindBoard(const cv::Mat& image, const BoardSpec& board) {
  cv::Mat gray;
  if (image.channels() == 1) gray = image;
  else cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  const cv::Size size(board.columns, board.rows);
  BoardView view;
  // The sector-based detector is sub-pixel accurate itself and finds only complete boards.
  if (!cv::findChessboardCornersSB(gray, size, view.corners, cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY))
    return std::nullopt;
  const cv::Scalar sharpness = cv::estimateChessboardSharpness(gray, size, view.corners);
  view.sharpness_px = sharpness[0];
  double sum = 0;
  int count = 0;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c + 1 < board.columns; ++c, ++count)
      sum += cv::norm(view.corners[r * board.columns + c + 1] - view.corners[r * board.columns + c]);
  view.square_px = count > 0 ? sum / count : 0.0;
  return view;
}

}  // namespace tcap
