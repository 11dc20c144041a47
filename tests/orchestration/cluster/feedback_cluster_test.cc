// Feedback across processes: tcap-fusion (--fit --feedback) renders every view's
// visibility mask of the fitted bodies and publishes it; two tcap-edge processes of the
// synthetic "handshake" world (--use-masks) attach the masks to their next frames'
// detections as occupancy priors tau. Fusion and the edges dump the masks they rendered
// and received (--dump-masks), which must be equal; fusion counts the views that reach it
// with tau;
// and a fusion node that dies must never hold an edge back.
//
// DDS domains: 140..149, derived from the PID (free between the total-capture cluster test,
// 130..139, and the monitor tests, 150..).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/occupancy/mask_exr.h"
#include "tests/orchestration/process/process_test_util.h"
#include "tests/support/vmc_receiver.h"

namespace tcap {
namespace {

const std::string kBin = TCAP_BIN_DIR;
constexpr int kCameras = 2;

using testing_process::SpawnLogged;
using testing_process::WaitExit;

using testing_process::ReadJson;
using testing_process::Slurp;

struct FeedbackCluster {
  std::filesystem::path dir;
  pid_t fusion = -1;
  std::vector<pid_t> edges;
  std::chrono::system_clock::time_point start;
  std::string Logs() const {
    std::string all = "fusion:\n" + Slurp(dir / "fusion.log");
    for (int c = 0; c < kCameras; ++c)
      all += "edge " + std::to_string(c) + ":\n" + Slurp(dir / ("edge" + std::to_string(c) + ".log"));
    return all;
  }
};

/// Fusion with --fit --feedback --dump-masks, one --use-masks edge per camera
/// (dumping what it received), the common start a few seconds ahead.
FeedbackCluster StartCluster(const std::string& name, int frames, int vmc_port) {
  FeedbackCluster c;
  c.dir = std::filesystem::temp_directory_path() / ("tcap_feedback_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(c.dir);
  std::filesystem::create_directories(c.dir);
  const std::string domain = std::to_string(140 + getpid() % 10);
  const std::vector<std::string> world = {"--synthetic-total",  "handshake", "--synthetic-cameras",
                                          std::to_string(kCameras), "--synthetic-frames", std::to_string(frames),
                                          "--domain", domain};
  std::vector<std::string> fusion = {kBin + "/tcap-fusion-sim", "--fit", "--feedback", "--dump-masks",
                                     (c.dir / "fusion_masks").string(), "--out", (c.dir / "out").string(), "--frames", std::to_string(frames),
                                     "--idle-timeout", "5", "--summary", (c.dir / "fusion.json").string()};
  fusion.insert(fusion.end(), world.begin(), world.end());
  if (vmc_port > 0) fusion.insert(fusion.end(), {"--vmc", "127.0.0.1:" + std::to_string(vmc_port)});
  c.fusion = SpawnLogged(fusion, (c.dir / "fusion.log").string());
  c.start = std::chrono::system_clock::now() + std::chrono::seconds(8);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(c.start.time_since_epoch()).count());
  for (int cam = 0; cam < kCameras; ++cam) {
    const std::string id = std::to_string(cam);
    // A generous mask age: the fits of a loaded test machine may lag a few frames.
    // Parts on: the hands and faces fitted into the bodies refine the tracked wrists and head.
    std::vector<std::string> edge = {kBin + "/tcap-edge-sim", "--camera", id, "--parts", "pipelined", "--use-masks",
                                     "--mask-max-age", "25",
                                     "--dump-masks", (c.dir / "edge_masks").string(), "--start-at-ns", start_ns,
                                     "--summary", (c.dir / ("edge" + id + ".json")).string()};
    edge.insert(edge.end(), world.begin(), world.end());
    c.edges.push_back(SpawnLogged(edge, (c.dir / ("edge" + id + ".log")).string()));
  }
  return c;
}

TEST(FeedbackCluster, EdgesReceiveTheMasksFusionRenderedAndSendTau) {
  constexpr int kFrames = 25;
  unit::VmcReceiver vmc(2);  // the fits also stream live to a VMC receiver per person
  ASSERT_TRUE(vmc.ok());
  const FeedbackCluster c = StartCluster("masks", kFrames, vmc.base_port());
  ASSERT_GT(c.fusion, 0);
  for (int e = 0; e < kCameras; ++e) EXPECT_EQ(WaitExit(c.edges[e], std::chrono::seconds(90)), 0) << c.Logs();
  ASSERT_EQ(WaitExit(c.fusion, std::chrono::seconds(90)), 0) << c.Logs();

  const nlohmann::json fusion = ReadJson(c.dir / "fusion.json");
  EXPECT_EQ(fusion["frames"], kFrames) << c.Logs();
  EXPECT_EQ(fusion["fit_failures"], 0) << c.Logs();
  EXPECT_EQ(fusion["masks_published"], kCameras * fusion["smpl_frames"].get<int>()) << c.Logs();
  // Every fitted person of every frame reached their VMC port, with all 52 bones.
  vmc.Stop();
  EXPECT_EQ(fusion["vmc_bundles"], fusion["fitted_bodies"]) << c.Logs();
  EXPECT_EQ(static_cast<int>(vmc.Arrivals(vmc.base_port()).size() + vmc.Arrivals(vmc.base_port() + 1).size()),
            fusion["vmc_bundles"].get<int>());
  EXPECT_GT(vmc.Arrivals(vmc.base_port() + 1).size(), 0u);  // the second person, on the next port
  EXPECT_EQ(vmc.Bones().size(), 52u);
  EXPECT_LT(vmc.WorstQuaternionError(), 1e-5);
  for (int e = 0; e < kCameras; ++e) {
    const nlohmann::json edge = ReadJson(c.dir / ("edge" + std::to_string(e) + ".json"));
    EXPECT_EQ(edge["published"], kFrames);
    EXPECT_GT(edge["masks_received"].get<int>(), 0) << c.Logs();
    EXPECT_EQ(edge["malformed_masks"], 0);
    EXPECT_GT(edge["frames_with_mask"].get<int>(), kFrames / 2) << c.Logs();
    EXPECT_EQ(edge["frames_with_mask"].get<int>() + edge["frames_without_mask"].get<int>(), kFrames);
  }

  // Every mask an edge received and used equals the one fusion rendered, channel for channel.
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(c.dir / "edge_masks")) {
    const auto fused = c.dir / "fusion_masks" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(fused)) << fused;
    const MaskExrImage received = ReadMaskExr(entry.path().string());
    const MaskExrImage rendered = ReadMaskExr(fused.string());
    EXPECT_EQ(received.width, rendered.width);
    EXPECT_EQ(received.height, rendered.height);
    EXPECT_EQ(received.channels, rendered.channels) << entry.path().filename();
    ++compared;
  }
  EXPECT_GT(compared, kCameras * 5);

  // The detections fusion received carry tau once the first masks came back.
  EXPECT_GT(fusion["views_with_tau"].get<int>(), kCameras * kFrames / 2) << c.Logs();
  // The fits' hands and faces refined the tracked wrists and heads (both people, most frames).
  EXPECT_GT(fusion["joints_refined"].get<int>(), kFrames) << c.Logs();
  std::filesystem::remove_all(c.dir);
}

TEST(FeedbackCluster, ADeadFusionNeverHoldsBackAnEdge) {
  constexpr int kFrames = 75;  // 3 s at 25 fps; fusion dies after about half of it
  const FeedbackCluster c = StartCluster("dead", kFrames, 0);
  ASSERT_GT(c.fusion, 0);
  std::this_thread::sleep_until(c.start + std::chrono::milliseconds(1500));
  kill(c.fusion, SIGKILL);
  WaitExit(c.fusion, std::chrono::seconds(5));
  for (int e = 0; e < kCameras; ++e) {
    ASSERT_EQ(WaitExit(c.edges[e], std::chrono::seconds(60)), 0) << c.Logs();
    const nlohmann::json edge = ReadJson(c.dir / ("edge" + std::to_string(e) + ".json"));
    EXPECT_EQ(edge["published"], kFrames) << c.Logs();  // every frame still went out
    // The masks stop with fusion: the frames past the mask age go out without priors.
    EXPECT_GT(edge["frames_without_mask"].get<int>(), 10) << c.Logs();
    EXPECT_EQ(edge["frames_with_mask"].get<int>() + edge["frames_without_mask"].get<int>(), kFrames);
    EXPECT_LT(edge["publish_max_ms"].get<double>(), 200.0) << c.Logs();
  }
  std::filesystem::remove_all(c.dir);
}

}  // namespace
}  // namespace tcap
