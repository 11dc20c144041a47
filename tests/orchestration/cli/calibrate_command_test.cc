#include "orchestration/cli/calibrate_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace tcap
