#include "orchestration/cli/calibration_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/io/calibration_io.h"
#include "orchestration/cli/cli.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kQca = TCAP_SHARED_DIR "/data/pose2sim-single/calibration/Calib.qca.txt";

// A scratch folder of this test, removed afterwards.
class CalibrationConvertTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tcap_calib_convert_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

void ExpectSameCameras(const std::vector<Camera>& a, const std::vector<Camera>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(a[i].name());
    EXPECT_EQ(a[i].name(), b[i].name());
    EXPECT_EQ(a[i].width(), b[i].width());
    EXPECT_EQ(a[i].height(), b[i].height());
    EXPECT_LT((a[i].K() - b[i].K()).norm(), 1e-9);
    EXPECT_LT((a[i].R() - b[i].R()).norm(), 1e-9);
    EXPECT_LT((a[i].t() - b[i].t()).norm(), 1e-9);
    ASSERT_EQ(a[i].distortion().size(), b[i].distortion().size());
    for (size_t k = 0; k < a[i].distortion().size(); ++k) EXPECT_NEAR(a[i].distortion()[k], b[i].distortion()[k], 1e-12);
  }
}

TEST_F(CalibrationConvertTest, QualisysToTomlToYamlToJsonKeepsTheCameras) {
  const std::vector<Camera> reference = LoadCalibration(kQca);
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrationConvert({kQca, Path("rig.toml")}, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("read 4 cameras from " + kQca + " (Qualisys .qca.txt)"),
                               HasSubstr("cam01        1088 x 1920  fx 1681.2 px  centre 1.90 m high"),
                               HasSubstr("cam02        1088 x 1920  fx 1673.7 px  centre 1.69 m high"),
                               HasSubstr("wrote 4 cameras to " + Path("rig.toml") + " (Pose2Sim/Anipose TOML)")));
  EXPECT_TRUE(err.str().empty());
  ASSERT_EQ(RunCalibrationConvert({Path("rig.toml"), Path("out/rig.yml")}, out, err), 0) << err.str();
  ASSERT_EQ(RunCalibrationConvert({Path("out/rig.yml"), Path("rig.json")}, out, err), 0) << err.str();
  ExpectSameCameras(reference, LoadCalibration(Path("rig.toml")));
  ExpectSameCameras(reference, LoadCalibration(Path("out/rig.yml")));
  ExpectSameCameras(reference, LoadCalibration(Path("rig.json")));
}

TEST_F(CalibrationConvertTest, ReportsSkippedMarkerCameras) {
  std::ifstream in(kQca);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "model=\"none\" point-count=\"999999999\" serial=\"cam04\"";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "model=\"Oqus 700+\" point-count=\"999999999\" serial=\"cam04\"");
  std::ofstream(Path("mixed.qca.txt")) << text;
  std::ostringstream out, err;
  ASSERT_EQ(RunCalibrationConvert({Path("mixed.qca.txt"), Path("rig.toml")}, out, err), 0) << err.str();
  EXPECT_THAT(out.str(), AllOf(HasSubstr("read 3 cameras"), HasSubstr("skipped cam04 (model \"Oqus 700+\"): not a video camera")));
  EXPECT_EQ(LoadCalibration(Path("rig.toml")).size(), 3u);
}

TEST_F(CalibrationConvertTest, BadInputExitsTwoWithTheMessage) {
  std::ostringstream out, err;
  EXPECT_EQ(RunCalibrationConvert({kQca, Path("rig.qca.txt")}, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr("tcap calibration convert: "), HasSubstr("does not write them")));
  EXPECT_TRUE(out.str().empty());  // nothing claimed before the write failed
  EXPECT_FALSE(std::filesystem::exists(Path("rig.qca.txt")));
  err.str("");
  EXPECT_EQ(RunCalibrationConvert({kQca, Path("rig.txt")}, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr("unknown calibration extension \".txt\""), HasSubstr(".toml")));
  err.str("");
  EXPECT_EQ(RunCalibrationConvert({Path("missing.toml"), Path("rig.yml")}, out, err), 2);
  EXPECT_THAT(err.str(), AllOf(HasSubstr(Path("missing.toml")), HasSubstr("cannot open")));
}

TEST_F(CalibrationConvertTest, TheCliRunsTheSubcommand) {
  std::vector<std::string> words = {"tcap", "calibration", "convert", kQca, Path("cli.toml")};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::ostringstream captured;
  std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
  const int rc = RunCli(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old);
  EXPECT_EQ(rc, 0);
  EXPECT_THAT(captured.str(), HasSubstr("wrote 4 cameras"));
  EXPECT_EQ(LoadCalibration(Path("cli.toml")).size(), 4u);
}

}  // namespace
}  // namespace tcap
