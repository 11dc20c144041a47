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
#include "tests/support/board_render.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using unit::DrawFlat;
using unit::FlatBoard;
const fs::path kFootage = fs::path(TCAP_SHARED_DIR) / "data/pose2sim-single/calibration";

constexpr int kWidth = 800, kHeight = 600;
const BoardSpec kBoard = ParseBoardSpec("checkerboard:7x5:0.04");

/// The truth of the synthetic camera: no distortion.
cv::Matx33d TrueK() { return {760.0, 0.0, 410.0, 0.0, 765.0, 290.0, 0.0, 0.0, 1.0}; }

/// The board rendered into the camera from a pose (board tilted by `tilt_x`, `tilt_y`
/// radians, its centre at `depth` metres, shifted by `shift` metres).
cv::Mat RenderBoard(const FlatBoard& flat, const BoardSpec& spec, double tilt_x, double tilt_y, double depth,
                    cv::Point2d shift) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  for (const cv::Point3f& p : spec.ObjectPoints()) centre_m += Eigen::Vector3d(p.x, p.y, 0) / spec.CornerCount();
  Eigen::Matrix3d K;
  const cv::Matx33d k = TrueK();
  K << k(0, 0), k(0, 1), k(0, 2), k(1, 0), k(1, 1), k(1, 2), k(2, 0), k(2, 1), k(2, 2);
  const Camera camera("synthetic", K, Eigen::Matrix<double, 3, 4>::Identity(), kWidth, kHeight);
  return unit::RenderBoard(flat, camera, R, Eigen::Vector3d(shift.x, shift.y, depth) - R * centre_m);
}

cv::Mat RenderBoard(double tilt_x, double tilt_y, double depth, cv::Point2d shift) {
  static const FlatBoard flat = DrawFlat(kBoard);
  return RenderBoard(flat, kBoard, tilt_x, tilt_y, depth, shift);
}

/// Eight views of `spec` at several tilts and positions.
std::vector<BoardObservation> SyntheticViews(const BoardSpec& spec = kBoard) {
  const FlatBoard flat = DrawFlat(spec);
  std::vector<BoardObservation> out;
  const double tilts[][2] = {{0.3, 0.0}, {-0.3, 0.1}, {0.0, 0.4}, {0.1, -0.4}, {0.35, 0.3}, {-0.3, -0.3}, {0.2, 0.2}, {-0.1, 0.35}};
  int i = 0;
  for (const auto& tilt : tilts) {
    const cv::Point2d shift(0.06 * ((i % 3) - 1), 0.05 * ((i % 2) ? 1 : -1));
    const cv::Mat image = RenderBoard(flat, spec, tilt[0], tilt[1], 0.55 + 0.05 * (i % 3), shift);
    out.push_back({"view " + std::to_string(i++), image.size(), FindBoard(image, spec)});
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

// A ChArUco board calibrates like a checkerboard, and is still found with part of it hidden.
TEST(IntrinsicCalibration, RecoversTheKFromChArUcoViewsAndKeepsPartlyHiddenBoards) {
  const BoardSpec charuco = ParseBoardSpec("charuco:8x6:0.035:0.026:DICT_4X4_50");
  std::vector<BoardObservation> views = SyntheticViews(charuco);
  for (const BoardObservation& v : views) {
    ASSERT_TRUE(v.board.has_value()) << v.name;
    EXPECT_GT(v.board->corners.size(), 0.8 * charuco.CornerCount()) << v.name;
  }
  const FlatBoard flat = DrawFlat(charuco);
  cv::Mat hidden = RenderBoard(flat, charuco, 0.25, -0.2, 0.55, {0.0, 0.0});
  hidden(cv::Rect(0, 0, kWidth / 2, kHeight)) = 120;  // the left half of the board behind something
  const std::optional<BoardView> partial = FindBoard(hidden, charuco);
  ASSERT_TRUE(partial.has_value());
  EXPECT_LT(partial->corners.size(), 0.7 * charuco.CornerCount());
  views.push_back({"half hidden", hidden.size(), partial});
  const IntrinsicResult r = CalibrateIntrinsics(views, charuco);
  const cv::Matx33d K = TrueK();
  EXPECT_NEAR(r.K(0, 0), K(0, 0), 0.005 * K(0, 0));
  EXPECT_NEAR(r.K(1, 1), K(1, 1), 0.005 * K(1, 1));
  EXPECT_NEAR(r.K(0, 2), K(0, 2), 3.0);
  EXPECT_NEAR(r.K(1, 2), K(1, 2), 3.0);
  EXPECT_LT(r.rms_px, 0.3);
  for (const ViewReport& v : r.views) EXPECT_TRUE(v.used) << v.name << ": " << v.rejected;
}

TEST(IntrinsicCalibration, AChArUcoBoardOfAnotherDictionarySaysSo) {
  const BoardSpec printed = ParseBoardSpec("charuco:8x6:0.035:0.026:DICT_4X4_50");
  const BoardSpec said = ParseBoardSpec("charuco:8x6:0.035:0.026:DICT_6X6_250");
  const FlatBoard flat = DrawFlat(printed);
  std::vector<BoardObservation> views;
  for (int i = 0; i < 4; ++i) {
    const cv::Mat image = RenderBoard(flat, printed, 0.1 * i, 0.2, 0.55, {0, 0});
    views.push_back({"view", image.size(), FindBoard(image, said)});
  }
  const std::string message = unit::InvalidArgumentMessage([&] { CalibrateIntrinsics(views, said); });
  EXPECT_NE(message.find("found in none of the 4 views"), std::string::npos) << message;
  EXPECT_NE(message.find("marker dictionary"), std::string::npos) << message;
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
