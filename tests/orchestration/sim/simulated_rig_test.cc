#include "orchestration/sim/simulated_rig.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(SimulatedRig, NoneWithoutSyntheticFlags) { EXPECT_FALSE(SimulatedRigFor(SimulationArgs{}, 25.0).has_value()); }

TEST(SimulatedRig, SyntheticRigGivesTheWorldsCamerasAndDetections) {
  SimulationArgs args;
  args.synthetic.cameras = 3;
  args.synthetic.people = 2;
  args.synthetic.frames = 5;
  const std::optional<SimulatedRig> rig = SimulatedRigFor(args, 25.0);
  ASSERT_TRUE(rig.has_value());
  EXPECT_FALSE(rig->has_parts);
  ASSERT_EQ(rig->cameras.size(), 3u);
  EXPECT_EQ(rig->cameras[1].name(), "1");
  SyntheticRigArgs synthetic = args.synthetic;
  synthetic.fps = 25.0;
  const SimulatedCamera camera = rig->open(1, false);
  const std::vector<ViewDetections> expected = SyntheticCameraFrames(synthetic, 1);
  ASSERT_EQ(camera.detections.size(), expected.size());
  EXPECT_EQ(camera.parts, nullptr);
  for (size_t f = 0; f < expected.size(); ++f) {
    ASSERT_EQ(camera.detections[f].candidates.size(), expected[f].candidates.size());
    for (size_t j = 0; j < expected[f].candidates.size(); ++j) {
      ASSERT_EQ(camera.detections[f].candidates[j].size(), expected[f].candidates[j].size());
      for (size_t c = 0; c < expected[f].candidates[j].size(); ++c)
        EXPECT_EQ(camera.detections[f].candidates[j][c].pixel, expected[f].candidates[j][c].pixel) << f << " " << j;
    }
  }
}

TEST(SimulatedRig, TotalWorldGivesPartSourcesOnlyWhenAsked) {
  SimulationArgs args;
  args.total.scenario = "handshake";
  args.synthetic.frames = 3;
  const std::optional<SimulatedRig> rig = SimulatedRigFor(args, 25.0);
  ASSERT_TRUE(rig.has_value());
  EXPECT_TRUE(rig->has_parts);
  const SyntheticTotalArgs total = CompleteTotalArgs(args, 25.0);
  EXPECT_EQ(rig->cameras.size(), SyntheticTotalCameras(total).size());
  EXPECT_EQ(rig->open(0, false).parts, nullptr);
  const SimulatedCamera camera = rig->open(0, true);
  EXPECT_NE(camera.parts, nullptr);
  EXPECT_EQ(camera.detections.size(), 3u);
}

TEST(SimulatedRig, CameraOverrideAppliesToTheTotalWorld) {
  SimulationArgs args;
  args.total.scenario = "handshake";
  args.synthetic.cameras = 4;
  args.synthetic.frames = 2;
  EXPECT_EQ(SimulatedRigFor(args, 25.0)->cameras.size(), 4u);
}

}  // namespace
}  // namespace tcap
