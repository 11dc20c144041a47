// Cluster configs whose cameras are video files or image folders: the `detectors:` block
// is validated naming the key, and both reach the edge and fusion command lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/io/io_error.h"
#include "orchestration/cluster/cluster_config.h"
#include "orchestration/cluster/cluster_run.h"
#include "orchestration/nodes/node_commands.h"

namespace tcap {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("tcap_camcfg_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

bool Has(const std::vector<std::string>& argv, const std::vector<std::string>& run) {
  return std::search(argv.begin(), argv.end(), run.begin(), run.end()) != argv.end();
}

TEST(ClusterCameraSources, VideoAndImageSourcesWithDetectorsReachTheCommandLines) {
  const std::string path = Write("ok",
                                 "name: cams\nrig: {calibration: calib.json}\n"
                                 "cameras: [{id: a, source: {video: a.avi, offset: 3}}, {id: b, source: {images: frames/b}}]\n"
                                 "detectors: {body: 384x640, hand: lite, models: models}\n");
  const ClusterConfig c = LoadClusterConfig(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  ASSERT_EQ(c.cameras.size(), 2u);
  EXPECT_EQ(c.cameras[0].source.kind, CameraSourceConfig::Kind::kVideo);
  EXPECT_EQ(c.cameras[0].source.frames, dir + "/a.avi");  // resolved against the config's folder
  EXPECT_EQ(c.cameras[1].source.kind, CameraSourceConfig::Kind::kImages);
  EXPECT_EQ(c.detectors.body, "384x640");
  EXPECT_EQ(c.detectors.hand, "lite");
  EXPECT_TRUE(c.FromFrames());
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  const auto specs = ClusterProcesses(c, args, 1);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_TRUE(Has(specs[0].argv, {"--layout", "COCO17"}));
  EXPECT_TRUE(Has(specs[1].argv, {"--video", dir + "/a.avi", "--body-model", "384x640", "--body-layout", "COCO17",
                                  "--models", dir + "/models"}));
  EXPECT_FALSE(Has(specs[1].argv, {"--parts"}));
  EXPECT_TRUE(Has(specs[2].argv, {"--images", dir + "/frames/b"}));
  // Recorded sources: fusion takes frames whole, edges advance on its acknowledgements,
  // each from its own offset; fusion's "no person" exit is final, not a crash to restart.
  EXPECT_TRUE(Has(specs[0].argv, {"--recorded"}));
  EXPECT_FALSE(Has(specs[0].argv, {"--expect-parts"}));  // no fit with parts here
  EXPECT_EQ(specs[0].final_exit_codes, std::vector<int>{kExitNoPeople});
  EXPECT_TRUE(Has(specs[1].argv, {"--paced", "--offset", "3"}));
  EXPECT_TRUE(Has(specs[2].argv, {"--paced"}));
  EXPECT_FALSE(Has(specs[2].argv, {"--offset"}));
  EXPECT_EQ(c.cameras[0].source.offset, 3);
  EXPECT_THROW(LoadClusterConfig(Write("negative", "name: n\nrig: {calibration: c.json}\n"
                                                   "cameras: [{id: a, source: {video: a.avi, offset: -1}}]\n")),
               IoError);
  // Recorded detections stay BODY25: no layout flag for their fusion.
  const ClusterConfig replay = LoadClusterConfig(
      Write("replay", "name: r\nrig: {calibration: c.json}\ncameras: [{id: a, source: {replay: d}}]\n"));
  EXPECT_FALSE(Has(ClusterProcesses(replay, args, 1)[0].argv, {"--layout"}));
}

TEST(ClusterCameraSources, PartsAndFitOnCameraFramesRunBody25) {
  const std::string path = Write("parts",
                                 "name: cams\nrig: {calibration: calib.json}\n"
                                 "cameras: [{id: a, source: {video: a.avi}}, {id: b, source: {video: b.avi}}]\n"
                                 "detectors: {hand: lite}\nparts: sync\nfit: true\n");
  const ClusterConfig c = LoadClusterConfig(path);
  EXPECT_EQ(c.FrameLayout(), "BODY25");
  ClusterRunArgs args;
  args.out = "/tmp/out";
  args.bin_dir = "/opt/tcap/bin";
  const auto specs = ClusterProcesses(c, args, 1);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_TRUE(Has(specs[0].argv, {"--fit"}));
  EXPECT_TRUE(Has(specs[0].argv, {"--layout", "BODY25", "--recorded"}));
  EXPECT_TRUE(Has(specs[0].argv, {"--expect-parts"}));  // fits wait for every view's parts
  for (int e = 1; e <= 2; ++e) {
    EXPECT_TRUE(Has(specs[e].argv, {"--body-layout", "BODY25"}));
    EXPECT_TRUE(Has(specs[e].argv, {"--hand-model", "lite", "--palm-model", "handdetect-128", "--search-interval", "2"}));
    EXPECT_TRUE(Has(specs[e].argv, {"--parts", "sync"}));
    EXPECT_FALSE(Has(specs[e].argv, {"--no-palm"}));
    EXPECT_FALSE(Has(specs[e].argv, {"--no-track"}));
  }
  // Tracking and the palm detector are chosen in the config too.
  const ClusterConfig fast = LoadClusterConfig(Write("fast",
                                                     "name: cams\nrig: {calibration: calib.json}\n"
                                                     "cameras: [{id: a, source: {video: a.avi}}]\n"
                                                     "detectors: {hand: lite, palm: false, track: false, "
                                                     "search_interval: 4, palm_model: handdetect}\n"
                                                     "parts: pipelined\n"));
  EXPECT_FALSE(fast.detectors.palm);
  EXPECT_FALSE(fast.detectors.track);
  EXPECT_EQ(fast.detectors.search_interval, 4);
  const auto fast_specs = ClusterProcesses(fast, args, 1);
  EXPECT_TRUE(Has(fast_specs[1].argv, {"--palm-model", "handdetect", "--search-interval", "4", "--no-palm", "--no-track"}));
}

TEST(ClusterCameraSources, ErrorsNameTheKey) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      LoadClusterConfig(Write("bad", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string rig = "name: x\nrig: {calibration: c.json}\n";
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {body: 512}\n", "detectors.body");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {hand: huge}\n", "detectors.hand");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {face: dlib}\n", "detectors.face");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {search_interval: 0}\n",
               "detectors.search_interval");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {track: maybe}\n", "detectors.track");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}]\ndetectors: {palm_model: yolo}\n",
               "detectors.palm_model");
  expect_error(rig + "cameras: [{id: a, source: {video: ''}}]\n", "cameras[0].source.video");
  expect_error(rig + "cameras: [{id: a, source: {video: a.avi}}, {id: b, source: {replay: d}}]\n",
               "cameras[1].source");
  expect_error("name: x\nrig: {synthetic: {}}\ncameras: [{id: '0', source: {video: a.avi}}]\n", "cameras[0].source");
}

}  // namespace
}  // namespace tcap
