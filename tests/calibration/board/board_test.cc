#include "calibration/board/board.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

TEST(UnitBoard, ParsesMetresAndMillimetres) {
  const BoardSpec a = ParseBoardSpec("checkerboard:4x7:0.06");
  EXPECT_EQ(a.columns, 4);
  EXPECT_EQ(a.rows, 7);
  EXPECT_DOUBLE_EQ(a.square, 0.06);
  EXPECT_DOUBLE_EQ(ParseBoardSpec("checkerboard:9x6:25mm").square, 0.025);
  EXPECT_DOUBLE_EQ(ParseBoardSpec("Checkerboard:9x6:.5m").square, 0.5);
  EXPECT_EQ(a.ToString(), "checkerboard:4x7:0.06");
}

TEST(UnitBoard, BadTextNamesTheTextAndTheForm) {
  for (const char* text : {"chessboard:4x7:0.06", "checkerboard:4x7", "checkerboard:1x7:0.06",
                                  "checkerboard:5x5:0.06", "checkerboard:4x7:0"}) {
    const std::string message = unit::InvalidArgumentMessage([&] { ParseBoardSpec(text); });
    const std::string quoted = fmt::format("\"{}\"", text);
    EXPECT_NE(message.find(quoted), std::string::npos) << message;
    EXPECT_NE(message.find("checkerboard:COLSxROWS:SQUARE"), std::string::npos) << message;
  }
}

TEST(UnitBoard, ParsesChArUcoBoardsBySquares) {
  const BoardSpec b = ParseBoardSpec("charuco:5x7:40mm:0.03:dict_5x5_100");
  EXPECT_EQ(b.kind, BoardKind::kCharuco);
  EXPECT_EQ(b.columns, 4);  // inner corners
  EXPECT_EQ(b.rows, 6);
  EXPECT_DOUBLE_EQ(b.square, 0.04);
  EXPECT_DOUBLE_EQ(b.marker, 0.03);
  EXPECT_EQ(b.dictionary, "DICT_5X5_100");
  EXPECT_EQ(b.ToString(), "charuco:5x7:0.04:0.03:DICT_5X5_100");
  EXPECT_EQ(ParseBoardSpec("charuco:5x7:0.04:0.03").dictionary, "DICT_4X4_50");
  ASSERT_EQ(b.ObjectPoints().size(), 24u);
  // Neighbouring corners one square apart, in the board plane.
  EXPECT_NEAR(cv::norm(b.ObjectPoints()[1] - b.ObjectPoints()[0]), 0.04, 1e-6);
  EXPECT_NEAR(cv::norm(b.ObjectPoints()[4] - b.ObjectPoints()[0]), 0.04, 1e-6);
  for (const cv::Point3f& q : b.ObjectPoints()) EXPECT_EQ(q.z, 0.0f);
}

TEST(UnitBoard, BadChArUcoTextNamesTheProblem) {
  EXPECT_NE(unit::InvalidArgumentMessage([] { ParseBoardSpec("charuco:5x7:0.04:0.05"); }).find("smaller than the square"),
            std::string::npos);
  const std::string dictionary = unit::InvalidArgumentMessage([] { ParseBoardSpec("charuco:5x7:0.04:0.03:DICT_9X9_1"); });
  EXPECT_NE(dictionary.find("DICT_9X9_1"), std::string::npos) << dictionary;
  EXPECT_NE(dictionary.find("DICT_4X4_50"), std::string::npos) << dictionary;
}

TEST(UnitBoard, APrintedBoardIsFoundWholeWithItsIds) {
  for (const char* text : {"checkerboard:6x4:0.03", "charuco:7x5:0.03:0.022"}) {
    const BoardSpec spec = ParseBoardSpec(text);
    const cv::Mat printed = DrawBoard(spec, 40, 30);
    EXPECT_EQ(printed.cols, (spec.columns + 1) * 40 + 60) << text;
    const std::optional<BoardView> view = FindBoard(printed, spec);
    ASSERT_TRUE(view.has_value()) << text;
    ASSERT_EQ(static_cast<int>(view->ids.size()), spec.CornerCount()) << text;
    EXPECT_NEAR(view->square_px, 40.0, 0.5) << text;
    EXPECT_EQ(view->RowNeighbours(spec).size(), static_cast<size_t>(spec.rows * (spec.columns - 1))) << text;
  }
}

TEST(UnitBoard, ObjectPointsGoRowByRowInTheBoardPlane) {
  const BoardSpec b = ParseBoardSpec("checkerboard:3x2:0.1");
  const std::vector<cv::Point3f> p = b.ObjectPoints();
  ASSERT_EQ(p.size(), 6u);
  EXPECT_FLOAT_EQ(p[1].x, 0.1f);
  EXPECT_FLOAT_EQ(p[1].y, 0.0f);
  EXPECT_FLOAT_EQ(p[3].x, 0.0f);
  EXPECT_FLOAT_EQ(p[3].y, 0.1f);
  for (const cv::Point3f& q : p) EXPECT_EQ(q.z, 0.0f);
}

}  // namespace
}  // namespace tcap
