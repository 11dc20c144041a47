// The cluster configs: the shipped ones load, bad ones name the file and the key.
#include "orchestration/cluster/cluster_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/io/io_error.h"
#include "orchestration/cluster/cluster_run.h"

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

TEST(ClusterConfig, SyntheticRigsRunTheSimulationNodesAndRealRigsTheProductNodes) {
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  const auto synthetic = ClusterProcesses(LoadClusterConfig(kConfigs + "/synthetic-8.yaml"), args, 0);
  ASSERT_EQ(synthetic.size(), 9u);
  EXPECT_EQ(synthetic[0].argv[0], "/opt/tcap/bin/tcap-fusion-sim");
  for (size_t i = 1; i < synthetic.size(); ++i) EXPECT_EQ(synthetic[i].argv[0], "/opt/tcap/bin/tcap-edge-sim") << i;
  const auto shelf = ClusterProcesses(LoadClusterConfig(kConfigs + "/shelf-replay.yaml"), args, 0);
  for (size_t i = 1; i < shelf.size(); ++i) EXPECT_EQ(shelf[i].argv[0], "/opt/tcap/bin/tcap-edge") << i;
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

// Issue 18: a key that is a list (yaml-cpp's conversion exception escaped the reader), a
// device or folder given as the config.
TEST(ClusterConfig, HostileFilesEndInIoErrors) {
  const auto message = [](const std::string& path) {
    try {
      LoadClusterConfig(path);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string list_key = Write("list_key", "name: a\n? [x, y]\n: 1\n");
  EXPECT_NE(message(list_key).find(list_key + ":"), std::string::npos) << message(list_key);
  EXPECT_NE(message("/dev/zero").find("/dev/zero: is not a regular file"), std::string::npos) << message("/dev/zero");
  const auto folder = std::filesystem::temp_directory_path() / "tcap_cfg_folder.yaml";
  std::filesystem::create_directories(folder);
  EXPECT_NE(message(folder.string()).find("is a folder"), std::string::npos) << message(folder.string());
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


TEST(ClusterConfig, SyntheticTotalRigWithPartsAndFit) {
  const ClusterConfig c = LoadClusterConfig(kConfigs + "/synthetic-total-6.yaml");
  EXPECT_TRUE(c.synthetic_total);
  EXPECT_FALSE(c.synthetic);
  EXPECT_TRUE(c.SyntheticWorld());
  EXPECT_EQ(c.synthetic_total_rig.scenario, "gestures");
  EXPECT_EQ(c.synthetic_total_rig.cameras, 6);  // the scenario's own count
  EXPECT_FALSE(c.synthetic_total_rig.cameras_given);
  EXPECT_EQ(c.cameras.size(), 6u);
  EXPECT_EQ(c.parts, "sync");
  EXPECT_TRUE(c.fit);
  EXPECT_EQ(c.dds_config, "loopback");
  for (const auto& cam : c.cameras) EXPECT_EQ(cam.host, "localhost");

  // Defaults: no fit, no parts; fusion.fit is the other spelling; a camera override.
  const ClusterConfig d = LoadClusterConfig(
      Write("total", "name: t\nrig: {synthetic_total: {scenario: interaction, seed: 4, cameras: 5}}\n"
                     "fusion: {fit: true}\nparts: pipelined\nskeleton_deadline_ms: 12.5\n"));
  EXPECT_EQ(d.synthetic_total_rig.cameras, 5);
  EXPECT_TRUE(d.synthetic_total_rig.cameras_given);
  EXPECT_EQ(d.synthetic_total_rig.seed, 4u);
  EXPECT_EQ(d.cameras.size(), 5u);
  EXPECT_TRUE(d.fit);
  EXPECT_EQ(d.parts, "pipelined");
  EXPECT_DOUBLE_EQ(d.skeleton_deadline_ms, 12.5);
  const ClusterConfig plain = LoadClusterConfig(kConfigs + "/synthetic-8.yaml");
  EXPECT_FALSE(plain.fit);
  EXPECT_EQ(plain.parts, "off");
  EXPECT_FALSE(plain.synthetic_total);
  const ClusterConfig off = LoadClusterConfig(Write("off", "name: t\nrig: {synthetic: {}}\nparts: off\nfit: false\n"));
  EXPECT_EQ(off.parts, "off");
}

TEST(ClusterConfig, PartsAndFitReachTheNodeCommands) {
  const ClusterConfig c = LoadClusterConfig(kConfigs + "/synthetic-total-6.yaml");
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  args.frames = 20;
  const auto specs = ClusterProcesses(c, args, 123);
  ASSERT_EQ(specs.size(), 7u);
  auto has = [](const std::vector<std::string>& argv, const std::string& flag, const std::string& value) {
    const auto it = std::find(argv.begin(), argv.end(), flag);
    return it != argv.end() && (value.empty() || (it + 1 != argv.end() && *(it + 1) == value));
  };
  const auto& fusion = specs[0].argv;
  EXPECT_TRUE(has(fusion, "--fit", ""));
  EXPECT_TRUE(has(fusion, "--synthetic-total", "gestures"));
  EXPECT_TRUE(has(fusion, "--synthetic-frames", "20"));
  EXPECT_FALSE(has(fusion, "--parts", ""));
  EXPECT_FALSE(has(fusion, "--synthetic-cameras", ""));  // the scenario's own count
  for (size_t i = 1; i < specs.size(); ++i) {
    EXPECT_TRUE(has(specs[i].argv, "--parts", "sync")) << specs[i].name;
    EXPECT_TRUE(has(specs[i].argv, "--skeleton-deadline-ms", "40")) << specs[i].name;
    EXPECT_TRUE(has(specs[i].argv, "--synthetic-total", "gestures")) << specs[i].name;
    EXPECT_FALSE(has(specs[i].argv, "--fit", "")) << specs[i].name;
  }
  // Parts off and no fit: none of the flags.
  for (const auto& spec : ClusterProcesses(LoadClusterConfig(kConfigs + "/synthetic-8.yaml"), args, 123)) {
    EXPECT_FALSE(has(spec.argv, "--fit", "")) << spec.name;
    EXPECT_FALSE(has(spec.argv, "--parts", "")) << spec.name;
    EXPECT_FALSE(has(spec.argv, "--synthetic-total", "")) << spec.name;
  }
}

TEST(ClusterConfig, PartsAndFitErrorsNameTheField) {
  auto expect_error = [](const std::string& text, const std::string& needle, const std::string& also = "") {
    const std::string path = Write("bad_parts", text);
    try {
      LoadClusterConfig(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(also), std::string::npos) << e.what();
    }
  };
  const std::string total = "name: x\nrig: {synthetic_total: {scenario: gestures}}\n";
  expect_error(total + "parts: always\n", "parts", "off, sync or pipelined");
  expect_error("name: x\nrig: {synthetic: {}}\nparts: sync\n", "parts", "synthetic_total");
  expect_error("name: x\nrig: {calibration: c.json}\ncameras: [{id: a, source: {replay: d}}]\nparts: pipelined\n",
               "parts", "synthetic_total");
  expect_error(total + "fit: maybe\n", "fit", "true or false");
  expect_error(total + "fusion: {fit: 3}\n", "fusion.fit", "true or false");
  expect_error(total + "fit: true\nfusion: {fit: false}\n", "fusion.fit", "give fit once");
  expect_error(total + "skeleton_deadline_ms: -1\n", "skeleton_deadline_ms", "must be");
  expect_error(total + "skeleton_deadline_ms: soon\n", "skeleton_deadline_ms", "a number");
  expect_error("name: x\nrig: {synthetic_total: {scenario: tango}}\n", "rig.synthetic_total.scenario", "gestures");
  expect_error("name: x\nrig: {synthetic_total: {seed: 2}}\n", "rig.synthetic_total.scenario", "missing");
  expect_error("name: x\nrig: {synthetic_total: {scenario: gestures, cameras: 1}}\n", "rig.synthetic_total.cameras",
               "2..64");
  expect_error("name: x\nrig: {synthetic_total: {scenario: gestures, people: 3}}\n", "rig.synthetic_total.people",
               "unknown key");
  expect_error("name: x\nrig: {synthetic_total: {scenario: gestures, seed: -3}}\n", "rig.synthetic_total.seed");
  expect_error("name: x\nrig: {synthetic_total: {scenario: gestures}, synthetic: {}}\n", "rig", "not both");
  expect_error(total + "cameras: [{id: '6'}]\n", "cameras", "0..5");
  expect_error(total + "fusion: {vmc: '127.0.0.1:39539'}\n", "fusion.vmc", "fit: true");
  expect_error(total + "fit: true\nfusion: {vmc: 'localhost'}\n", "fusion.vmc", "HOST:PORT");
}

// Names, hosts and images are pasted into container files and node command lines: a quote
// or a newline in one (an injected `privileged: true`, an extra flag) is refused, naming the key.
TEST(ClusterConfig, NamesHostsAndImagesCannotCarryQuotesOrNewlines) {
  auto expect_error = [](const std::string& text, const std::string& key) {
    try {
      LoadClusterConfig(Write("inject", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not allowed"), std::string::npos) << e.what();
    }
  };
  const std::string rig = "rig: {synthetic: {cameras: 2}}\n";
  expect_error("name: \"a\\\"\\n    privileged: true\"\n" + rig, "name");
  expect_error("name: t\nimage: 'tcap --metrics 0.0.0.0:1'\n" + rig, "image");
  expect_error("name: t\n" + rig + "fusion: {host: 'fusion --metrics 0.0.0.0:1'}\n", "fusion.host");
  expect_error("name: t\nrig: {calibration: c.json}\ncameras: [{id: \"a'b\", source: {replay: d}}]\n",
               "cameras[0].id");
  expect_error("name: t\nrig: {calibration: c.json}\ncameras: [{id: a, host: \"h\\nx\", source: {replay: d}}]\n",
               "cameras[0].host");
  EXPECT_NO_THROW(LoadClusterConfig(Write("fine", "name: studio-A_1.2\nimage: registry.local:5000/tcap@sha256\n" + rig)));
}

// The live outputs of fusion: the VMC stream and the web viewer reach its command line.
TEST(ClusterConfig, VmcAndViewerReachTheFusionCommand) {
  const ClusterConfig c = LoadClusterConfig(Write(
      "live", "name: t\nrig: {synthetic_total: {scenario: gestures}}\nfit: true\n"
              "fusion: {vmc: '10.0.0.7:39539', viewer: '0.0.0.0:8088', viewer_token_file: /etc/tcap/viewer_token, "
              "metrics: ''}\n"));
  EXPECT_EQ(c.vmc, "10.0.0.7:39539");
  EXPECT_EQ(c.viewer, "0.0.0.0:8088");
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  const std::vector<std::string> fusion = ClusterProcesses(c, args, 123)[0].argv;  // a copy: the specs are a temporary
  const auto after = [&](const std::string& flag) {
    const auto it = std::find(fusion.begin(), fusion.end(), flag);
    return it == fusion.end() || it + 1 == fusion.end() ? std::string() : *(it + 1);
  };
  EXPECT_EQ(after("--vmc"), "10.0.0.7:39539");
  EXPECT_EQ(after("--viewer"), "0.0.0.0:8088");
  EXPECT_EQ(after("--viewer-token-file"), "/etc/tcap/viewer_token");
}

// HTTP endpoints off loopback need a token file; `security:` secures every node.
TEST(ClusterConfig, EndpointsOffLoopbackNeedATokenAndSecurityReachesEveryNode) {
  const std::string rig = "name: t\nrig: {synthetic: {cameras: 2}}\n";
  for (const char* fusion : {"{metrics: '0.0.0.0:9464'}", "{viewer: '10.0.0.2:8088'}"}) {
    try {
      LoadClusterConfig(Write("open", rig + "fusion: " + std::string(fusion) + "\n"));
      ADD_FAILURE() << "accepted " << fusion;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("token_file"), std::string::npos) << e.what();
    }
  }
  const ClusterConfig c = LoadClusterConfig(
      Write("secured", rig + "security: sec\nfusion: {metrics: '0.0.0.0:9464', metrics_token_file: token}\n"));
  const std::string dir = (std::filesystem::temp_directory_path() / "sec").string();
  EXPECT_EQ(c.security, dir);  // resolved against the config's folder
  ClusterRunArgs args;
  args.out = "/tmp/out";
  for (const ProcessSpec& p : ClusterProcesses(c, args, 0)) {
    const auto it = std::find(p.argv.begin(), p.argv.end(), "--security");
    ASSERT_NE(it, p.argv.end()) << p.name;
    EXPECT_EQ(*(it + 1), dir + "/" + p.name);
  }
}

}  // namespace
}  // namespace tcap
