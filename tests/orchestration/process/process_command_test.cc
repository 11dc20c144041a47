// tcap process on inputs as real rigs hand them over: image folders, unequal lengths (the
// run stops at the shortest and says so), per-camera offsets, and frames without people
// (a run that found nobody exits 3, never a silent success). Real people:
// real_footage_test.cc.
#include "orchestration/process/process_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "common/geometry/camera.h"
#include "common/io/calibration_io.h"
#include "orchestration/process/run_manifest.h"
#include "orchestration/nodes/node_commands.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/camera/group_photo.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;

Camera Coded(const std::string& name, double x) {
  const Eigen::Vector3d centre(x, -3, 1.5);
  Eigen::Matrix3d K;
  K << 150, 0, 80, 0, 150, 60, 0, 0, 1;
  return Camera(name, K, CamFromWorldLookingAt(centre, {0, 0, 1}), testing_capture::kWidth, testing_capture::kHeight);
}

TEST(ProcessCommand, UnequalImageFoldersStopAtTheShortestWithOffsetsAndNobodyExitsThree) {
  if (!std::filesystem::is_directory(testing_camera::ModelDir())) GTEST_SKIP() << "no models: run tcap models import";
  testing_io::ScratchDir dir;
  std::filesystem::create_directories(dir.Path("inputs/a"));
  std::filesystem::create_directories(dir.Path("inputs/b"));
  testing_capture::WriteImages(dir.Path("inputs/a"), 6, 0);
  testing_capture::WriteImages(dir.Path("inputs/b"), 5, 1);
  SaveCalibration(dir.Path("rig.json"), {Coded("a", -1), Coded("b", 1)});
  ProcessArgs args;
  args.calibration = dir.Path("rig.json");
  args.inputs = {dir.Path("inputs")};
  args.offsets = {0, 2};  // b from its frame 2: 3 frames left, a has 6
  args.out = dir.Path("run");
  args.detectors.models = testing_camera::ModelDir();
  args.fps = 10;
  args.report = false;
  std::ostringstream out, err;
  EXPECT_EQ(RunProcess(args, out, err), kExitNoPeople);  // coded blocks and noise: nobody
  EXPECT_THAT(out.str(), HasSubstr("stopping at the shortest, b with 3 frames"));
  EXPECT_THAT(out.str(), HasSubstr("(from frame 2)"));
  EXPECT_THAT(err.str(), HasSubstr("no person was found in 3 frames"));
  const RunManifest manifest = ReadRunManifest(RunManifestPath(dir.Path("run")));
  EXPECT_EQ(manifest.frames, 3);
  ASSERT_EQ(manifest.cameras.size(), 2u);
  EXPECT_EQ(manifest.cameras[0].kind, "images");
  EXPECT_EQ(manifest.cameras[1].offset, 2);
  EXPECT_EQ(manifest.cameras[1].size_rule, "exact");
  EXPECT_TRUE(std::filesystem::exists(dir.Path("run/keypoints3d/000002.json")));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("run/keypoints3d/000003.json")));
}

TEST(ProcessCommand, UnusableInputExitsTwoNamingIt) {
  testing_io::ScratchDir dir;
  SaveCalibration(dir.Path("rig.json"), {Coded("a", -1), Coded("b", 1)});
  ProcessArgs args;
  args.calibration = dir.Path("rig.json");
  std::filesystem::create_directories(dir.Path("inputs"));
  args.inputs = {dir.Path("inputs")};
  args.out = dir.Path("run");
  std::ostringstream out, err;
  EXPECT_EQ(RunProcess(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("give one input per camera"));
  args.parts = "sometimes";
  EXPECT_EQ(RunProcess(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("--parts must be off, sync or pipelined"));
}

}  // namespace
}  // namespace tcap
