// The cluster configs: the shipped ones load, bad ones name the file and the key.
#include "orchestration/cluster_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/io/io_error.h"
#include "orchestration/cluster_run.h"

namespace tcap {
namespace {

const std::string kConfigs = std::string(TCAP_SOURCE_DIR) + "/orchestration/configs";

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("tcap_cfg_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(ClusterConfig, ShelfReplayResolvesPathsAgainstTheConfigFolder) {
  const ClusterConfig c = LoadClusterConfig(kConfigs + "/shelf-replay.yaml");
  EXPECT_EQ(c.name, "shelf-replay");
  EXPECT_FALSE(c.synthetic);
  ASSERT_EQ(c.cameras.size(), 5u);
  EXPECT_TRUE(std::filesystem::exists(c.calibration)) << c.calibration;
  EXPECT_TRUE(std::filesystem::exists(c.cameras[3].source.detections + "/3.txt")) << c.cameras[3].source.detections;
  EXPECT_EQ(c.frames, 301);
}

TEST(ClusterConfig, SyntheticRigsListTheirCameras) {
  const ClusterConfig eight = LoadClusterConfig(kConfigs + "/synthetic-8.yaml");
  EXPECT_TRUE(eight.synthetic);
  EXPECT_EQ(eight.cameras.size(), 8u);
  EXPECT_EQ(eight.cameras[5].host, "capture-b");
  EXPECT_EQ(eight.dds_config, "lan-unicast");
  EXPECT_EQ(eight.dds_peers.size(), 2u);
  const ClusterConfig twelve = LoadClusterConfig(kConfigs + "/synthetic-12.yaml");
  EXPECT_EQ(twelve.cameras.size(), 12u);  // all cameras of the rig by default
  EXPECT_EQ(twelve.synthetic_rig.people, 6);
}

TEST(ClusterConfig, ProcessesAreFusionThenOneEdgePerCamera) {
  const ClusterConfig c = LoadClusterConfig(kConfigs + "/shelf-replay.yaml");
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  const auto specs = ClusterProcesses(c, args, 123);
  ASSERT_EQ(specs.size(), 6u);
  EXPECT_EQ(specs[0].argv[0], "/opt/tcap/bin/tcap-fusion");
  EXPECT_EQ(specs[3].name, "edge-2");
  const auto& e = specs[3].argv;
  EXPECT_NE(std::find(e.begin(), e.end(), "123"), e.end());  // the common start time
  EXPECT_NE(std::find(e.begin(), e.end(), c.cameras[2].source.detections), e.end());
}

TEST(ClusterConfig, ErrorsNameTheFileAndTheKey) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    const std::string path = Write("bad", text);
    try {
      LoadClusterConfig(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("rig: {synthetic: {cameras: 4}}\n", "name");
  expect_error("name: x\nfps: fast\nrig: {synthetic: {}}\n", "fps");
  expect_error("name: x\nrig: {synthetic: {cameras: 1}}\n", "rig.synthetic.cameras");
  expect_error("name: x\nrig: {calibration: c.json}\ncameras: [{id: a}]\n", "cameras[0].source");
  expect_error("name: x\nrig: {synthetic: {}}\ncameras: [{id: '0'}, {id: '0'}]\n", "listed twice");
  expect_error("name: x\nrig: {synthetic: {}}\ndds: {config: lan-unicast}\n", "dds.peers");
  expect_error("name: x\nrig: {synthetic: {}}\nwhatever: 1\n", "unknown key");
  expect_error("name: [unclosed\n", "not valid YAML");
}

}  // namespace
}  // namespace tcap
