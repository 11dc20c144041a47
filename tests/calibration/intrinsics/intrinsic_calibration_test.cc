#include "calibration/intrinsics/intrinsic_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "common/io/calibration_qualisys.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
const fs::path kFootage = fs::path(TCAP_SHARED_DIR) / "data/pose2sim-single/calibration";

constexpr int kWidth = 800, kHeight = 600;
const BoardSpec kBoard = ParseBoardSpec("checkerboard:7x5:0.04");

/// The truth of the synthetic camera: no distortion.
cv::Matx33d TrueK() { return {760.0, 0.0, 410.0, 0.0, 765.0, 290.0, 0.0, 0.0, 1.0}; }

/// The board rendered into the camera from a pose (board tilted by `tilt_x`, `tilt_y`
/// radians, its centre at `depth` metres, shifted by `shift` metres).
cv::Mat RenderBoard(double tilt_x, double tilt_y, double depth, cv::Point2d shift) {
  constexpr int kSquarePx = 40, kMargin = 40;
  const int cols = kBoard.columns + 1, rows = kBoard.rows + 1;
  cv::Mat board(rows * kSquarePx + 2 * kMargin, cols * kSquarePx + 2 * kMargin, CV_8U, cv::Scalar(255));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if ((r + c) % 2 == 0) board(cv::Rect(kMargin + c * kSquarePx, kMargin + r * kSquarePx, kSquarePx, kSquarePx)) = 0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  // Board pixel -> board metres (inner corner (0, 0) at the origin, as ObjectPoints has it).
  const double m = kBoard.square / kSquarePx, origin = kMargin + kSquarePx;
  const Eigen::Vector3d centre_m(0.5 * (kBoard.columns - 1) * kBoard.square, 0.5 * (kBoard.rows - 1) * kBoard.square, 0);
  const Eigen::Vector3d t = Eigen::Vector3d(shift.x, shift.y, depth) - R * centre_m;
  Eigen::Matrix3d plane;
  plane << R.col(0), R.col(1), t;
  Eigen::Matrix3d to_metres;
  to_metres << m, 0, -origin * m, 0, m, -origin * m, 0, 0, 1;
  Eigen::Matrix3d K;
  const cv::Matx33d k = TrueK();
  K << k(0, 0), k(0, 1), k(0, 2), k(1, 0), k(1, 1), k(1, 2), k(2, 0), k(2, 1), k(2, 2);
  const Eigen::Matrix3d H = K * plane * to_metres;
  cv::Mat Hcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv.at<double>(r, c) = H(r, c);
  cv::Mat image;
  cv::warpPerspective(board, image, Hcv, cv::Size(kWidth, kHeight), cv::INTER_AREA, cv::BORDER_CONSTANT, cv::Scalar(120));
  return image;
}

std::vector<BoardObservation> SyntheticViews() {
  std::vector<BoardObservation> out;
  const double tilts[][2] = {{0.3, 0.0}, {-0.3, 0.1}, {0.0, 0.4}, {0.1, -0.4}, {0.35, 0.3}, {-0.3, -0.3}, {0.2, 0.2}, {-0.1, 0.35}};
  int i = 0;
  for (const auto& tilt : tilts) {
    const cv::Point2d shift(0.06 * ((i % 3) - 1), 0.05 * ((i % 2) ? 1 : -1));
    const cv::Mat image = RenderBoard(tilt[0], tilt[1], 0.55 + 0.05 * (i % 3), shift);
    out.push_back({"view " + std::to_string(i++), image.size(), FindBoard(image, kBoard)});
  }
  return out;
}

TEST(IntrinsicCalibration, RecoversTheKOfRenderedBoardViews) {
  const std::vector<BoardObservation> views = SyntheticViews();
  for (const BoardObservation& v : views) ASSERT_TRUE(v.board.has_value()) << v.name;
  const IntrinsicResult r = CalibrateIntrinsics(views, kBoard);
  const cv::Matx33d K = TrueK();
  EXPECT_NEAR(r.K(0, 0), K(0, 0), 0.005 * K(0, 0));
  EXPECT_NEAR(r.K(1, 1), K(1, 1), 0.005 * K(1, 1));
  EXPECT_NEAR(r.K(0, 2), K(0, 2), 3.0);
  EXPECT_NEAR(r.K(1, 2), K(1, 2), 3.0);
  EXPECT_LT(std::abs(r.distortion[0]), 0.02);
  EXPECT_LT(r.rms_px, 0.3);
  EXPECT_EQ(r.size, cv::Size(kWidth, kHeight));
  for (const ViewReport& v : r.views) EXPECT_TRUE(v.used) << v.name << ": " << v.rejected;
}

TEST(IntrinsicCalibration, BlurredMissingAndOddSizedViewsAreLeftOutWithTheReason) {
  std::vector<BoardObservation> views = SyntheticViews();
  cv::Mat blurred = RenderBoard(0.2, -0.2, 0.5, {0, 0});
  cv::GaussianBlur(blurred, blurred, cv::Size(0, 0), 6.0);
  views.push_back({"blurred", blurred.size(), FindBoard(blurred, kBoard)});
  ASSERT_TRUE(views.back().board.has_value()) << "the blurred board must still be found for this test";
  views.push_back({"no board", cv::Size(kWidth, kHeight), std::nullopt});
  BoardObservation odd = views[0];
  odd.name = "odd size";
  odd.size = cv::Size(640, 480);
  views.push_back(odd);
  const IntrinsicResult r = CalibrateIntrinsics(views, kBoard);
  const auto report = [&](const std::string& name) {
    for (const ViewReport& v : r.views)
      if (v.name == name) return v;
    return ViewReport{};
  };
  EXPECT_NE(report("blurred").rejected.find("blurred"), std::string::npos) << report("blurred").rejected;
  EXPECT_FALSE(report("blurred").used);
  EXPECT_NE(report("no board").rejected.find("not found"), std::string::npos);
  EXPECT_NE(report("odd size").rejected.find("640 x 480"), std::string::npos);
  EXPECT_TRUE(report("view 0").used);
}

TEST(IntrinsicCalibration, TooFewViewsSayWhatToDo) {
  std::vector<BoardObservation> views = SyntheticViews();
  views.resize(3);
  const std::string message = unit::InvalidArgumentMessage([&] { CalibrateIntrinsics(views, kBoard); });
  EXPECT_NE(message.find("3 usable board views, 4 needed"), std::string::npos) << message;
  EXPECT_NE(message.find("take more photos"), std::string::npos) << message;
}

TEST(IntrinsicCalibration, AWrongBoardSizeIsNamedWithTheFix) {
  const cv::Mat image = RenderBoard(0.2, 0.1, 0.55, {0, 0});
  const BoardSpec squares = ParseBoardSpec("checkerboard:8x6:0.04");  // squares counted, not inner corners
  std::vector<BoardObservation> views;
  for (int i = 0; i < 5; ++i) views.push_back({"view", image.size(), FindBoard(image, squares)});
  const std::string message = unit::InvalidArgumentMessage([&] { CalibrateIntrinsics(views, squares); });
  EXPECT_NE(message.find("found in none of the 5 views"), std::string::npos) << message;
  EXPECT_NE(message.find("inner corners, not squares"), std::string::npos) << message;
}

// The shared real footage: each phone's 7 checkerboard photos (4 x 7 inner corners, 60 mm)
// against the Qualisys calibration of the same phones. Focal lengths agree within 1 % and
// the radial distortion closely; the principal points only within ~50 px, because the
// photos hold the board near the image centre (see the coverage picture).
TEST(RealIntrinsics, CheckerboardPhotosAgreeWithTheMarkerSystem) {
  std::vector<std::string> skipped;
  const std::vector<Camera> qualisys = LoadCalibrationQualisys((kFootage / "Calib.qca.txt").string(), &skipped);
  const BoardSpec board = ParseBoardSpec("checkerboard:4x7:60mm");
  for (const Camera& truth : qualisys) {
    std::vector<BoardObservation> views;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kFootage / "intrinsics" / ("int_" + truth.name() + "_img")))
      files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const cv::Mat image = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
      views.push_back({f.filename().string(), image.size(), FindBoard(image, board)});
    }
    const IntrinsicResult r = CalibrateIntrinsics(views, board);
    EXPECT_NEAR(r.K(0, 0), truth.K()(0, 0), 0.01 * truth.K()(0, 0)) << truth.name();
    EXPECT_NEAR(r.K(1, 1), truth.K()(1, 1), 0.01 * truth.K()(1, 1)) << truth.name();
    EXPECT_NEAR(r.K(0, 2), truth.K()(0, 2), 50.0) << truth.name();
    EXPECT_NEAR(r.K(1, 2), truth.K()(1, 2), 50.0) << truth.name();
    EXPECT_NEAR(r.distortion[0], truth.distortion()[0], 0.01) << truth.name();
    EXPECT_LT(r.rms_px, 0.5) << truth.name();
  }
}

}  // namespace
}  // namespace tcap
