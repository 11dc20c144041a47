// tcap-fusion's verdict on a run: a run that produced no person never ends as a silent
// success, and a run where most views were missing says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "orchestration/nodes/node_commands.h"
#include "orchestration/sim/simulated_rig.h"

namespace tcap {
namespace {

TEST(FusionCommand, ARunThatProducedNoPersonExitsWithItsOwnStatusAndSaysWhy) {
  SimulationArgs simulation;
  simulation.synthetic.cameras = 3;  // a rig, but no edge ever sends
  const SimulatedRig rig = *SimulatedRigFor(simulation, 25.0);
  FusionArgs args;
  args.idle_timeout_s = 0.2;   // gives up after 6 x this without a first sample
  args.dds.domain = 170 + getpid() % 10;  // only health (the monitor tests) may share it
  const std::filesystem::path summary =
      std::filesystem::temp_directory_path() / ("fusion_command_" + std::to_string(getpid()) + ".json");
  args.summary = summary.string();
  std::ostringstream out, err;
  EXPECT_EQ(RunFusionCommand(args, out, err, &rig), kExitNoPeople);
  EXPECT_THAT(err.str(), ::testing::HasSubstr("no person was produced in 0 frames"));
  EXPECT_THAT(err.str(), ::testing::HasSubstr("--domain"));

  // The printed lines and the summary come from one table: the same figures in both.
  EXPECT_THAT(out.str(), ::testing::HasSubstr("tcap-fusion: frames: frames 0, complete_frames 0"));
  nlohmann::json json;
  std::ifstream(summary) >> json;
  std::filesystem::remove(summary);
  EXPECT_EQ(json["frames"], 0);
  EXPECT_EQ(json["recorded"], false);
  EXPECT_TRUE(json.contains("fit_p50_ms"));  // a line not printed (no --fit) is still in the JSON
  ASSERT_EQ(json["cameras"].size(), 3u);
  EXPECT_EQ(json["cameras"][2]["name"], "2");
  EXPECT_EQ(json["cameras"][2]["received"], 0);
}

TEST(FusionCommand, TheProductNodeNeedsACalibrationFile) {
  FusionArgs args;
  args.calibration = "/nonexistent/calibration.json";
  std::ostringstream out, err;
  EXPECT_EQ(RunFusionCommand(args, out, err), 2);
  EXPECT_THAT(err.str(), ::testing::HasSubstr("/nonexistent/calibration.json"));
}

}  // namespace
}  // namespace tcap
