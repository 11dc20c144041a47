#include "calibration/intrinsics/board.h"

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
