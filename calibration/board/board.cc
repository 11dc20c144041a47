#include "calibration/board/board.h"

#include <fmt/format.h>

#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <stdexcept>

namespace tcap {
namespace {

/// A length with an optional unit: "0.06", "60mm", "0.06m".
double Length(const std::ssub_match& number, const std::ssub_match& unit) {
  const bool mm = unit.matched && (unit.str() == "mm" || unit.str() == "MM");
  return std::stod(number.str()) * (mm ? 0.001 : 1.0);
}

std::invalid_argument BadBoard(const std::string& text, const std::string& why) {
  return std::invalid_argument(
      "board \"" + text + "\": " + why +
      " (expected checkerboard:COLSxROWS:SQUARE, inner corners and the square side in metres, e.g. "
      "checkerboard:4x7:0.06 or checkerboard:4x7:60mm; or charuco:SQUARESXxSQUARESY:SQUARE:MARKER[:DICT], squares "
      "and the square and marker sides, e.g. charuco:5x7:40mm:30mm:DICT_4X4_50)");
}

BoardSpec ParseCharuco(const std::string& text, const std::smatch& m) {
  BoardSpec board;
  board.kind = BoardKind::kCharuco;
  const int squares_x = std::stoi(m[1]), squares_y = std::stoi(m[2]);
  board.columns = squares_x - 1;
  board.rows = squares_y - 1;
  board.square = Length(m[3], m[4]);
  board.marker = Length(m[5], m[6]);
  board.dictionary = m[7].matched ? m[7].str() : "DICT_4X4_50";
  for (char& c : board.dictionary) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (squares_x < 3 || squares_y < 3) throw BadBoard(text, "a ChArUco board needs at least 3 x 3 squares");
  if (board.square <= 0 || board.marker <= 0 || board.marker >= board.square)
    throw BadBoard(text, "the marker side must be > 0 and smaller than the square side");
  detail::CharucoObjectPoints(board);  // validates the dictionary
  return board;
}

}  // namespace

std::vector<cv::Point3f> BoardSpec::ObjectPoints() const {
  if (kind == BoardKind::kCharuco) return detail::CharucoObjectPoints(*this);
  std::vector<cv::Point3f> points;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      points.emplace_back(static_cast<float>(c * square), static_cast<float>(r * square), 0.0f);
  return points;
}

std::string BoardSpec::ToString() const {
  if (kind == BoardKind::kCharuco)
    return fmt::format("charuco:{}x{}:{:g}:{:g}:{}", columns + 1, rows + 1, square, marker, dictionary);
  return fmt::format("checkerboard:{}x{}:{:g}", columns, rows, square);
}

BoardSpec ParseBoardSpec(const std::string& text) {
  static const std::regex checker(R"(checkerboard:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm|m)?)", std::regex::icase);
  static const std::regex charuco(
      R"(charuco:(\d+)x(\d+):([0-9]*\.?[0-9]+)(mm|m)?:([0-9]*\.?[0-9]+)(mm|m)?(?::(DICT_\w+))?)", std::regex::icase);
  std::smatch m;
  if (std::regex_match(text, m, charuco)) return ParseCharuco(text, m);
  if (!std::regex_match(text, m, checker)) throw BadBoard(text, "not understood");
  BoardSpec board;
  board.columns = std::stoi(m[1]);
  board.rows = std::stoi(m[2]);
  board.square = Length(m[3], m[4]);
  if (board.columns < 2 || board.rows < 2) throw BadBoard(text, "a board needs at least 2 x 2 inner corners");
  if (board.columns == board.rows)
    throw BadBoard(text, "a square board's corners are ambiguous under rotation; use COLS != ROWS");
  if (board.square <= 0) throw BadBoard(text, "the square side must be > 0");
  return board;
}

std::vector<cv::Point3f> BoardView::ObjectPoints(const BoardSpec& board) const {
  const std::vector<cv::Point3f> all = board.ObjectPoints();
  std::vector<cv::Point3f> points;
  for (int id : ids) points.push_back(all.at(id));
  return points;
}

std::vector<std::pair<int, int>> BoardView::RowNeighbours(const BoardSpec& board) const {
  std::vector<int> index_of(board.CornerCount(), -1);
  for (size_t i = 0; i < ids.size(); ++i) index_of[ids[i]] = static_cast<int>(i);
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < ids.size(); ++i)
    if ((ids[i] + 1) % board.columns != 0 && index_of[ids[i] + 1] >= 0)
      pairs.emplace_back(static_cast<int>(i), index_of[ids[i] + 1]);
  return pairs;
}

double BoardView::MeanSquarePx(const BoardSpec& board) const {
  double sum = 0;
  const std::vector<std::pair<int, int>> pairs = RowNeighbours(board);
  for (const auto& [a, b] : pairs) sum += cv::norm(corners[b] - corners[a]);
  return pairs.empty() ? 0.0 : sum / pairs.size();
}

cv::Mat DrawBoard(const BoardSpec& board, int square_px, int margin_px) {
  if (square_px < 8 || margin_px < 0)
    throw std::invalid_argument(fmt::format("DrawBoard: square_px {} must be >= 8 and margin_px {} >= 0", square_px,
                                            margin_px));
  if (board.kind == BoardKind::kCharuco) return detail::DrawCharuco(board, square_px, margin_px);
  const int squares_x = board.columns + 1, squares_y = board.rows + 1;
  cv::Mat image(squares_y * square_px + 2 * margin_px, squares_x * square_px + 2 * margin_px, CV_8U, cv::Scalar(255));
  for (int r = 0; r < squares_y; ++r)
    for (int c = 0; c < squares_x; ++c)
      if ((r + c) % 2 == 0)
        image(cv::Rect(margin_px + c * square_px, margin_px + r * square_px, square_px, square_px)) = 0;
  return image;
}

std::optional<BoardView> FindBoard(const cv::Mat& image, const BoardSpec& board, int min_charuco_corners) {
  cv::Mat gray;
  if (image.channels() == 1) gray = image;
  else cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  if (board.kind == BoardKind::kCharuco) return detail::FindCharuco(gray, board, min_charuco_corners);
  const cv::Size size(board.columns, board.rows);
  BoardView view;
  // The sector-based detector is sub-pixel accurate itself and finds only complete boards.
  if (!cv::findChessboardCornersSB(gray, size, view.corners, cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY))
    return std::nullopt;
  view.ids.resize(view.corners.size());
  std::iota(view.ids.begin(), view.ids.end(), 0);
  view.sharpness_px = cv::estimateChessboardSharpness(gray, size, view.corners)[0];
  view.square_px = view.MeanSquarePx(board);
  return view;
}

}  // namespace tcap
