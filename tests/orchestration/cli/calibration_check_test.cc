#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/io/calibration_io.h"
#include "common/recording/recording_writer.h"
#include "orchestration/cli/calibration_command.h"
#include "orchestration/cli/cli.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kShelf = TCAP_SHARED_DIR "/data/shelf";

class CalibrationCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tcap_calib_check_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  /// A recording of two people walking in a four-camera ring, seen exactly, except that
  /// camera 1's detections are 12 px to the right from frame `moved_from` on.
  std::string WriteRecording(const std::vector<Camera>& rig, int frames, int moved_from) {
    const std::string path = Path("run.tcaprec");
    RecordingWriter writer(path, rig, Body25Layout(), {.sync_every_record = false});
    for (int f = 0; f < frames; ++f) {
      const double a = 0.02 * f, b = 1.0 - 0.015 * f;
      FrameDetections views = unit::ProjectPeople(rig, Body25Layout(),
                                                  {unit::Person(1.2 * std::cos(a), 1.2 * std::sin(a), a + M_PI / 2),
                                                   unit::Person(0.5 * std::cos(b), 0.5 * std::sin(b), b - M_PI / 2)},
                                                  unit::OwnerPaf(0.9, 0.0))
                                  .frame;
      if (f >= moved_from)
        for (auto& joint : views[1].candidates)
          for (JointCandidate& c : joint) c.pixel.x() += 12.0;
      for (int c = 0; c < static_cast<int>(rig.size()); ++c) writer.Append(c, f, 1000 * f, 1000 * f + 10, views[c]);
    }
    writer.Close();
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(CalibrationCheckTest, ShelfWithItsCalibrationIsConsistentAndExitsZero) {
  const std::string detections = kShelf + "/detection", calibration = kShelf + "/calibration.json";
  std::vector<std::string> args = {"tcap", "calibration", "check", "--detections", detections, "--calibration",
                                   calibration};
  std::vector<char*> raw;
  for (std::string& a : args) raw.push_back(a.data());
  testing::internal::CaptureStdout();
  const int rc = RunCli(static_cast<int>(raw.size()), raw.data());
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_THAT(printed, AllOf(HasSubstr("5 cameras, 301 frames of " + detections + ", windows of 50 frames"),
                             HasSubstr("every camera is consistent with the others"), Not(HasSubstr("MOVED"))));
}

TEST_F(CalibrationCheckTest, ShelfWithOneCameraTurnedOneDegreeNamesItAndExitsOne) {
  std::vector<Camera> rig = LoadCalibration(kShelf + "/calibration.json");
  const Camera& c = rig[3];
  Eigen::Matrix<double, 3, 4> turned;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  turned << turn * c.R(), turn * c.t();
  rig[3] = Camera(c.name(), c.K(), turned, c.width(), c.height());
  SaveCalibration(Path("turned.json"), rig);
  CalibrationCheckArgs args;
  args.detections = kShelf + "/detection";
  args.calibration = Path("turned.json");
  args.json = Path("out/check.json");
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 1) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("MOVED at frame 0"),
                               HasSubstr("camera 3 moved at about frame 0: residual shift"),
                               HasSubstr("(off from its first frames); recalibrate it with tcap calibrate extrinsics "
                                         "--from-people --calibration " + args.calibration + " --detections " +
                                         args.detections),
                               Not(HasSubstr("camera 0 moved")), Not(HasSubstr("consistent"))));
  std::ifstream file(args.json);
  const nlohmann::json j = nlohmann::json::parse(file);
  EXPECT_TRUE(j["moved"].get<bool>());
  ASSERT_EQ(j["cameras"].size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(j["cameras"][k]["moved"].get<bool>(), k == 3) << k;
  EXPECT_EQ(j["cameras"][3]["windows"].size(), 7u);
  EXPECT_GT(j["cameras"][3]["windows"][0]["shift_px"].get<double>(), 15.0);
}

TEST_F(CalibrationCheckTest, ARecordingWhoseCameraMovedMidRunSaysFromWhichFrame) {
  const std::vector<Camera> rig = unit::Rig(4);
  CalibrationCheckArgs args;
  args.recording = WriteRecording(rig, 260, 163);
  args.windows = true;
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 1) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("4 cameras, 260 frames of " + args.recording),
                               HasSubstr("camera 1 moved at about frame 163: residual shift 0.0 px -> 12.0 px"),
                               HasSubstr("--calibration <the rig's calibration file> --recording|--detections "
                                         "<footage filmed after frame 163>"),
                               HasSubstr("150-199"), HasSubstr("suspect")));
  // The same rig given as a calibration file checks the same; one naming other cameras is refused.
  SaveCalibration(Path("rig.json"), rig);
  args.calibration = Path("rig.json");
  out.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 1) << err.str();
  std::vector<Camera> renamed = rig;
  renamed[0] = Camera("x", rig[0].K(), rig[0].cam_from_world(), rig[0].width(), rig[0].height());
  SaveCalibration(Path("renamed.json"), renamed);
  args.calibration = Path("renamed.json");
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr("tcap calibration check: " + args.recording + ": camera 0 is \"0\""),
                               HasSubstr("renamed.json names it")));
}

TEST_F(CalibrationCheckTest, BadInputExitsTwoNamingTheFile) {
  std::ostringstream out, err;
  CalibrationCheckArgs args;
  args.detections = kShelf + "/detection";
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("--detections needs --calibration"));
  args.calibration = Path("missing.json");
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr(Path("missing.json")));
  args.detections.clear();
  args.calibration.clear();
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("give either --recording or --detections"));
  std::ofstream(Path("junk.tcaprec")) << "not a recording";
  args.recording = Path("junk.tcaprec");
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr(args.recording));
  args.recording = WriteRecording(unit::Rig(2), 5, 100);
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr(args.recording + ": 2 cameras; the check needs at least 3"));
  args.recording = WriteRecording(unit::Rig(3), 5, 100);
  args.window_frames = 0;
  err.str("");
  EXPECT_EQ(RunCalibrationCheck(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("window_frames"));
}

}  // namespace
}  // namespace tcap
