// tcap replay end to end on the first Shelf frames: EasyMocap files out, clear errors in.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/io/keypoints3d_io.h"
#include "orchestration/process/replay.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

std::filesystem::path TempFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tcap_replay_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(Replay, WritesOneEasyMocapFilePerFrame) {
  const auto out = TempFolder("ok");
  ReplayArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = kShelf + "/detection";
  args.out = out.string();
  args.first_frame = 0;
  args.last_frame = 9;
  std::ostringstream log, err;
  ASSERT_EQ(RunReplay(args, log, err), 0) << err.str();
  EXPECT_NE(log.str().find("10 frames"), std::string::npos) << log.str();
  for (int f = 0; f <= 9; ++f) {
    const auto people = ReadKeypoints3D((out / "keypoints3d" / Keypoints3DFileName(f)).string());
    ASSERT_GE(people.size(), 2u) << "frame " << f;  // two actors stand in the first frames
    for (const auto& p : people) {
      EXPECT_EQ(p.joints.cols(), 25);
      EXPECT_GT(p.joints(3, 1), 0.0);  // the neck is estimated
      EXPECT_GT(p.joints(2, 1), 1.0);  // ... and is above the floor (z up, metres)
      EXPECT_LT(p.joints(2, 1), 2.0);
    }
  }
  EXPECT_FALSE(std::filesystem::exists(out / "keypoints3d" / Keypoints3DFileName(10)));
  std::filesystem::remove_all(out);
}

TEST(Replay, MissingDetectionsGiveExitCode2AndNameTheFile) {
  const auto out = TempFolder("missing");
  std::filesystem::create_directories(out);
  ReplayArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = out.string();
  args.out = (out / "result").string();
  std::ostringstream log, err;
  EXPECT_EQ(RunReplay(args, log, err), 2);
  EXPECT_NE(err.str().find("0.txt"), std::string::npos) << err.str();
  std::filesystem::remove_all(out);
}

TEST(Replay, EmptyFrameRangeIsAnError) {
  ReplayArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = kShelf + "/detection";
  args.out = TempFolder("empty").string();
  args.first_frame = 400;
  std::ostringstream log, err;
  EXPECT_EQ(RunReplay(args, log, err), 2);
  EXPECT_NE(err.str().find("301 frames"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace tcap
