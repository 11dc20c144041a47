// Command-line values checked where they enter (issue 18): NaN, infinities and values out of
// range are refused by name with the range, output paths are checked before any work, a
// one-camera rig is refused naming its file, and no command's exception aborts the process.
#include "orchestration/nodes/option_checks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/io/calibration_io.h"
#include "orchestration/cli/cli.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;

/// Parses `value` for a double option checked by `check`; returns CLI11's error or "".
std::string ParseDouble(const std::string& value, const CLI::Validator& check) {
  CLI::App app;
  double x = 1;
  app.add_option("--x", x)->check(check);
  try {
    app.parse(std::vector<std::string>{value, "--x"});  // CLI11 takes the reversed list
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionChecks, FiniteRangeRefusesNanInfinityAndOutOfRangeStatingTheRange) {
  const CLI::Validator score = FiniteRange(0, 1);
  EXPECT_EQ(ParseDouble("0.5", score), "");
  EXPECT_EQ(ParseDouble("1", score), "");
  for (const char* bad : {"nan", "-nan", "inf", "-inf", "1.5", "-0.1"})
    EXPECT_THAT(ParseDouble(bad, score), HasSubstr("is not a finite number in [0, 1]")) << bad;
  const CLI::Validator rate = FiniteAbove(0);
  EXPECT_EQ(ParseDouble("25", rate), "");
  for (const char* bad : {"0", "-5", "nan", "inf"})
    EXPECT_THAT(ParseDouble(bad, rate), HasSubstr("is not a finite number > 0")) << bad;
}

TEST(OptionChecks, EveryFloatingPointOptionRefusesNanOnceAsked) {
  CLI::App app;
  CLI::App* sub = app.add_subcommand("run");
  double rate = 1;
  int count = 1;
  std::string name;
  sub->add_option("--rate", rate);
  sub->add_option("--count", count);
  sub->add_option("--name", name);
  RefuseNonFiniteNumbers(app);
  EXPECT_THROW(app.parse(std::vector<std::string>{"nan", "--rate", "run"}), CLI::ValidationError);
  app.clear();
  EXPECT_NO_THROW(app.parse(std::vector<std::string>{"inf", "--name", "2.5", "--rate", "run"}));  // a name may be "inf"
  EXPECT_EQ(rate, 2.5);
}

class OutputPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("option_checks_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "a_file") << "x";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(OutputPaths, AFolderIsCreatedAndAFileOrUnwritablePathIsRefusedNamingTheFlag) {
  EXPECT_NO_THROW(PrepareOutputFolder(dir_ / "new" / "run", "--out"));
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "new" / "run"));
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "new" / "run"));  // the probe file is gone
  try {
    PrepareOutputFolder(dir_ / "a_file", "--out");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--out"));
    EXPECT_THAT(e.what(), HasSubstr("is a file"));
  }
  EXPECT_THROW(PrepareOutputFolder("/proc/tcap-cannot-be-here", "--out"), std::invalid_argument);
  EXPECT_THROW(PrepareOutputFolder(dir_ / "a_file" / "below", "--out"), std::invalid_argument);
}

TEST_F(OutputPaths, AnOutputFileMayNotBeAFolderAndItsFolderMustBeWritable) {
  EXPECT_NO_THROW(CheckOutputFile(dir_ / "sub" / "summary.json", "--summary"));
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "sub"));
  try {
    CheckOutputFile(dir_, "--summary");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--summary"));
    EXPECT_THAT(e.what(), HasSubstr("is a folder"));
  }
  EXPECT_THROW(CheckOutputFile("/proc/tcap-nope/summary.json", "--record"), std::invalid_argument);
}

TEST_F(OutputPaths, ARecordingNeverTruncatesAnEarlierOne) {
  const std::filesystem::path run = dir_ / "run.tcaprec";
  EXPECT_EQ(UnusedPath(run), run);
  std::ofstream(run) << "earlier";
  EXPECT_EQ(UnusedPath(run), dir_ / "run.1.tcaprec");
  std::ofstream(dir_ / "run.1.tcaprec") << "restart";
  EXPECT_EQ(UnusedPath(run), dir_ / "run.2.tcaprec");
}

TEST(OptionChecks, ARigNeedsTwoCamerasAndTheMessageNamesTheFile) {
  EXPECT_NO_THROW(RequireTwoCameras("rig.json", 2));
  try {
    RequireTwoCameras("rig.json", 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("rig.json holds 1 camera;"));
    EXPECT_THAT(e.what(), HasSubstr("at least 2"));
  }
}

TEST(OptionChecks, ACommandsExceptionBecomesAMessageAndAnExitCode) {
  std::ostringstream err;
  EXPECT_EQ(RunGuarded("tcap x", [] { return 0; }, err), 0);
  EXPECT_EQ(RunGuarded("tcap x", []() -> int { throw std::invalid_argument("bad --fps"); }, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("tcap x: error: bad --fps"));
  EXPECT_EQ(RunGuarded("tcap x", []() -> int { throw std::runtime_error("disk full"); }, err), 1);
  EXPECT_THAT(err.str(), HasSubstr("tcap x: error: disk full"));
}

/// Runs `tcap ARGS`, capturing stderr.
int Tcap(std::vector<std::string> words, std::string* err_text) {
  words.insert(words.begin(), "tcap");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::ostringstream err;
  std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
  std::streambuf* old_out = std::cout.rdbuf(err.rdbuf());
  const int rc = RunCli(static_cast<int>(argv.size()), argv.data());
  std::cerr.rdbuf(old);
  std::cout.rdbuf(old_out);
  *err_text = err.str();
  return rc;
}

// The probe's cases (issue 18): each aborted tcap replay before.
TEST_F(OutputPaths, ReplayRefusesBadValuesAndOutputsWithAMessageInsteadOfAborting) {
  const std::string shelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";
  const std::vector<std::string> base = {"replay", "--calibration", shelf + "/calibration.json", "--detections",
                                         shelf + "/detection", "--last-frame", "1"};
  std::string err;
  for (const char* fps : {"0", "-5", "nan"}) {
    std::vector<std::string> words = base;
    words.insert(words.end(), {"--out", (dir_ / "r").string(), "--fps", fps});
    EXPECT_NE(Tcap(words, &err), 0) << fps;
    EXPECT_THAT(err, HasSubstr("--fps: '" + std::string(fps) + "' is not a finite number > 0"));
  }
  std::vector<std::string> words = base;
  words.insert(words.end(), {"--out", (dir_ / "r").string(), "--smoothing-beta", "-1"});
  EXPECT_NE(Tcap(words, &err), 0);
  EXPECT_THAT(err, HasSubstr("--smoothing-beta"));
  words = base;
  words.insert(words.end(), {"--out", (dir_ / "a_file").string()});
  EXPECT_EQ(Tcap(words, &err), 2);
  EXPECT_THAT(err, HasSubstr("tcap replay: error: --out"));
  // One camera: the calibration is named, and nothing aborts.
  SaveCalibration((dir_ / "one.json").string(), {LoadCalibration(shelf + "/calibration.json").front()});
  words = {"replay", "--calibration", (dir_ / "one.json").string(), "--detections", shelf + "/detection",
           "--out", (dir_ / "r").string()};
  EXPECT_NE(Tcap(words, &err), 0);
  EXPECT_THAT(err, HasSubstr("one.json holds 1 camera"));
}

}  // namespace
}  // namespace tcap
