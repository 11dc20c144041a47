#include "orchestration/cli/calibrate_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "calibration/extrinsics/rig_comparison.h"
#include "common/io/calibration_io.h"
#include "common/recording/recording_writer.h"
#include "tests/support/board_render.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

std::filesystem::path Scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tcap_calibrate_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Shelf's streams are synchronised: every offset is 0, printed for `tcap process` and written
// as JSON. (The library test shifts them by known offsets.)
TEST(CalibrateSync, ShelfIsInSyncAndTheOffsetsAreWrittenForProcessAndTheCluster) {
  const auto dir = Scratch("shelf");
  CalibrateSyncArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = kShelf + "/detection";
  args.out = (dir / "sync/offsets.json").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrateSync(args, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("--offsets 0,0,0,0,0"), HasSubstr("{id: 3, source: {..., offset: 0}}")));
  EXPECT_THAT(out.str(), ::testing::Not(HasSubstr("warning")));
  std::ifstream file(args.out);
  const nlohmann::json j = nlohmann::json::parse(file);
  for (const char* camera : {"0", "1", "2", "3", "4"}) {
    EXPECT_EQ(j["offsets"][camera], 0) << camera;
    EXPECT_GT(j["confidence"][camera].get<double>(), 0.5) << camera;
  }
  std::filesystem::remove_all(dir);
}

TEST(CalibrateSync, AMissingCameraOrBadOptionEndsWithTheReason) {
  const auto dir = Scratch("bad");
  std::filesystem::copy_file(kShelf + "/detection/0.txt", dir / "0.txt");
  CalibrateSyncArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = dir.string();
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrateSync(args, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr("1.txt"), HasSubstr("camera \"1\" not found")));
  args.detections = kShelf + "/detection";
  args.max_offset = -1;
  err.str("");
  EXPECT_EQ(RunCalibrateSync(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("max_offset"));
  std::filesystem::remove_all(dir);
}

// One phone of the shared footage: the calibration written is one LoadCalibration reads back
// with the printed K, and the coverage picture is written.
TEST(CalibrateIntrinsics, PhotosGiveACalibrationFileAndACoveragePicture) {
  const auto dir = Scratch("intrinsics");
  CalibrateIntrinsicsArgs args;
  args.images = std::string(TCAP_SHARED_DIR) + "/data/pose2sim-single/calibration/intrinsics/int_cam02_img";
  args.board = "checkerboard:4x7:60mm";
  args.camera = "cam02";
  args.out = (dir / "cam02.toml").string();
  args.coverage = (dir / "coverage.png").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrateIntrinsics(args, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("cam02_06_int.jpg             left out: board not found"),
                               HasSubstr("over 6 of 7 views")));
  const std::vector<Camera> cameras = LoadCalibration(args.out);
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0].name(), "cam02");
  EXPECT_EQ(cameras[0].width(), 1088);
  EXPECT_NEAR(cameras[0].K()(0, 0), 1674, 10);
  EXPECT_THAT(out.str(), HasSubstr(fmt::format("fx {:.2f}", cameras[0].K()(0, 0))));
  EXPECT_TRUE(std::filesystem::file_size(args.coverage) > 0);
  std::filesystem::remove_all(dir);
}

// A video of a ChArUco board moved in front of a camera (MJPG in AVI, as OpenCV writes it):
// every frame is sampled and the camera's K comes back through the video path.
TEST(CalibrateIntrinsics, AVideoOfABoardGivesTheCamerasK) {
  const auto dir = Scratch("intrinsics_video");
  Eigen::Matrix3d K;
  K << 900, 0, 330, 0, 905, 235, 0, 0, 1;
  const Camera camera("phone", K, Eigen::Matrix<double, 3, 4>::Identity(), 640, 480);
  const BoardSpec board = ParseBoardSpec("charuco:7x5:0.03:0.022");
  const unit::FlatBoard flat = unit::DrawFlat(board);
  const std::string video = (dir / "board.avi").string();
  cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(640, 480), false);
  ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MJPG video here";
  for (int f = 0; f < 20; ++f) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5 * std::sin(0.9 * f), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(0.5 * std::cos(0.7 * f), Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
    const Eigen::Vector3d t = Eigen::Vector3d(0.07 * std::sin(f), 0.05 * std::cos(1.3 * f), 0.45) -
                              R * Eigen::Vector3d(0.09, 0.06, 0);  // the board's centre ahead
    writer.write(unit::RenderBoard(flat, camera, R, t));
  }
  writer.release();
  CalibrateIntrinsicsArgs args;
  args.video = video;
  args.every = 1;
  args.board = board.ToString();
  args.out = (dir / "phone.json").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrateIntrinsics(args, out, err), 0) << err.str() << out.str();
  EXPECT_THAT(out.str(), HasSubstr("frame 19"));
  const Camera got = LoadCalibration(args.out)[0];
  EXPECT_NEAR(got.K()(0, 0), 900, 9);
  EXPECT_NEAR(got.K()(1, 1), 905, 9);
  EXPECT_NEAR(got.K()(0, 2), 330, 5);
  EXPECT_NEAR(got.K()(1, 2), 235, 5);
  std::filesystem::remove_all(dir);
}

TEST(CalibrateIntrinsics, BadBoardTextOrAFolderWithoutPhotosEndsWithTheReason) {
  const auto dir = Scratch("intrinsics_bad");
  CalibrateIntrinsicsArgs args;
  args.images = dir.string();
  args.board = "checkerboard:4x7:60mm";
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrateIntrinsics(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("no photos"));
  args.board = "chess:4x7";
  err.str("");
  EXPECT_EQ(RunCalibrateIntrinsics(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("checkerboard:COLSxROWS:SQUARE"));
  std::filesystem::remove_all(dir);
}

// A recording (what tcap process and the cluster write) of two people walking in a synthetic
// rig: the poses come back, --compare says how close, and a calibration whose cameras are
// not the recording's is refused naming both.
TEST(CalibrateExtrinsics, FromARecordingOfTwoWalkingPeople) {
  const auto dir = Scratch("extrinsics_recording");
  const std::vector<Camera> truth = unit::Rig(4);
  {
    RecordingWriter writer((dir / "run.tcaprec").string(), truth, Body25Layout(), {.sync_every_record = false});
    for (int f = 0; f < 80; ++f) {
      const double a = 0.05 * f, b = 1.0 - 0.04 * f;
      const FrameDetections views =
          unit::ProjectPeople(truth, Body25Layout(),
                              {unit::Person(1.2 * std::cos(a), 1.2 * std::sin(a), a + M_PI / 2),
                               unit::Person(0.5 * std::cos(b), 0.5 * std::sin(b), b - M_PI / 2)},
                              unit::OwnerPaf(0.9, 0.0))
              .frame;
      for (int c = 0; c < 4; ++c) writer.Append(c, f, 1000 * f, 1000 * f + 10, views[c]);
    }
    writer.Close();
  }
  SaveCalibration((dir / "truth.json").string(), truth);
  CalibrateExtrinsicsArgs args;
  args.calibration = (dir / "truth.json").string();
  args.recording = (dir / "run.tcaprec").string();
  args.compare = args.calibration;
  args.person_height = 1.75;
  args.out = (dir / "rig.toml").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrateExtrinsics(args, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("rotation 0.00 deg, centre 0.0 cm"), HasSubstr("wrote")));
  EXPECT_EQ(LoadCalibration(args.out).size(), 4u);
  std::vector<Camera> renamed = truth;
  renamed[1] = Camera("other", truth[1].K(), truth[1].cam_from_world(), truth[1].width(), truth[1].height());
  SaveCalibration((dir / "renamed.json").string(), renamed);
  args.calibration = (dir / "renamed.json").string();
  args.compare.clear();
  err.str("");
  EXPECT_EQ(RunCalibrateExtrinsics(args, out, err), 2);
  // (The JSON file keeps its cameras sorted by name, so "other" moved to the end.)
  EXPECT_THAT(err.str(), AllOf(HasSubstr("run.tcaprec: camera 1 is \"1\""), HasSubstr("renamed.json names it")));
  std::filesystem::remove_all(dir);
}

TEST(CalibrateExtrinsics, ACameraWithoutDetectionsEndsWithTheReason) {
  const auto dir = Scratch("extrinsics_bad");
  std::filesystem::copy_file(kShelf + "/detection/0.txt", dir / "0.txt");
  CalibrateExtrinsicsArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = dir.string();
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrateExtrinsics(args, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr("tcap calibrate extrinsics"), HasSubstr("camera \"1\" not found")));
  std::filesystem::remove_all(dir);
}

// Board photos of a 4-camera ring, one folder per camera, a capture per file name: the rig
// comes back in metres, and a camera without its folder is named.
TEST(CalibrateExtrinsics, FromPhotosOfAChArUcoBoard) {
  const auto dir = Scratch("extrinsics_board");
  const std::vector<Camera> truth = unit::Rig(4);
  SaveCalibration((dir / "rig.json").string(), truth);
  const BoardSpec board = ParseBoardSpec(unit::kRingBoard);
  const unit::FlatBoard flat = unit::DrawFlat(board);
  for (const Camera& camera : truth) std::filesystem::create_directories(dir / "photos" / camera.name());
  for (int k = 0; k < 20; ++k) {
    const RigidTransform world_from_board = unit::BoardInRing(k);
    for (const Camera& camera : truth) {
      if ((camera.center() - world_from_board.t).dot(-world_from_board.R.col(2)) <= 0) continue;  // behind it
      const Eigen::Matrix3d R = camera.R() * world_from_board.R;
      const Eigen::Vector3d t = camera.R() * world_from_board.t + camera.t();
      cv::imwrite((dir / "photos" / camera.name() / fmt::format("capture{:02}.png", k)).string(),
                  unit::RenderBoard(flat, camera, R, t));
    }
  }
  CalibrateExtrinsicsArgs args;
  args.calibration = (dir / "rig.json").string();
  args.board = unit::kRingBoard;
  args.images = (dir / "photos").string();
  args.compare = args.calibration;
  args.out = (dir / "posed.toml").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrateExtrinsics(args, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("(reference)"), HasSubstr("world: the board in capture \"capture")));
  const RigComparison cmp = CompareRigs(LoadCalibration(args.out), truth);
  EXPECT_NEAR(cmp.scale, 1.0, 0.003) << out.str();
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 0.1) << c;
    EXPECT_LT(cmp.centre_m[c], 0.01) << c;
  }
  std::filesystem::remove_all(dir / "photos" / "2");
  std::ostringstream out2, err2;
  EXPECT_EQ(RunCalibrateExtrinsics(args, out2, err2), 2);
  EXPECT_THAT(err2.str(), AllOf(HasSubstr("photos/2: no folder of camera \"2\""), HasSubstr("<images>/<camera name>/")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tcap
