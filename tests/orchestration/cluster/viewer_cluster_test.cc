// The live 3D viewer of a running fusion node: tcap-fusion-sim --fit --viewer on loopback
// with two tcap-edge-sim nodes (the handshake world: two people), opened by headless
// Chromium while frames stream (tests/support/headless_chromium.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "tests/orchestration/process/process_test_util.h"
#include "tests/support/headless_chromium.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using testing_process::Slurp;
using testing_process::SpawnLogged;
using testing_process::WaitExit;

const std::string kBin = TCAP_BIN_DIR;

/// The viewer's address fusion printed in its log ("" until it did).
std::string ViewerUrl(const fs::path& log) {
  std::smatch m;
  const std::string text = Slurp(log);
  return std::regex_search(text, m, std::regex("viewer at (http://[0-9.:]+/)")) ? m[1].str() : "";
}

TEST(ViewerCluster, ChromiumDrawsTheLivePeopleAndFramesAdvance) {
  if (!unit::HasChromium()) GTEST_SKIP() << "chromium is not installed (bash scripts/setup.sh --tests)";
  const fs::path dir = fs::temp_directory_path() / ("tcap_viewer_cluster_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 750 frames at 25 fps: 30 s of streaming, for the browser to join in the middle even
  // when a loaded machine takes many seconds to start it.
  const std::vector<std::string> world = {"--synthetic-total", "handshake", "--synthetic-cameras", "2",
                                          "--synthetic-frames", "750", "--domain",
                                          std::to_string(150 + getpid() % 10)};
  std::vector<std::string> fusion = {kBin + "/tcap-fusion-sim", "--fit", "--out", (dir / "out").string(),
                                     "--frames", "750", "--idle-timeout", "5", "--viewer", "127.0.0.1:0"};
  fusion.insert(fusion.end(), world.begin(), world.end());
  const pid_t fusion_pid = SpawnLogged(fusion, (dir / "fusion.log").string());
  ASSERT_GT(fusion_pid, 0);
  const auto start = std::chrono::system_clock::now() + std::chrono::seconds(4);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
  std::vector<pid_t> edges;
  for (const char* camera : {"0", "1"}) {
    std::vector<std::string> edge = {kBin + "/tcap-edge-sim", "--camera", camera, "--parts", "pipelined",
                                     "--start-at-ns", start_ns};
    edge.insert(edge.end(), world.begin(), world.end());
    edges.push_back(SpawnLogged(edge, (dir / ("edge" + std::string(camera) + ".log")).string()));
  }
  std::string url;
  for (int i = 0; i < 100 && url.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    url = ViewerUrl(dir / "fusion.log");
  }
  ASSERT_FALSE(url.empty()) << Slurp(dir / "fusion.log");
  std::this_thread::sleep_until(start + std::chrono::seconds(1));  // frames are flowing

  const fs::path screenshot = dir / "live_viewer.png";
  const std::string dom = unit::OpenInChromium(url, screenshot, dir / "chromium", 2000);
  EXPECT_EQ(unit::BodyAttribute(dom, "people"), 2) << dom.substr(0, 2000);
  EXPECT_GE(unit::BodyAttribute(dom, "frames-drawn"), 5);  // live frames advance
  EXPECT_GT(unit::BodyAttribute(dom, "frame"), 25);
  EXPECT_TRUE(fs::exists(screenshot));
  std::cout << "screenshot: " << screenshot.string() << std::endl;

  for (pid_t edge : edges) EXPECT_EQ(WaitExit(edge, std::chrono::seconds(90)), 0);
  EXPECT_EQ(WaitExit(fusion_pid, std::chrono::seconds(90)), 0) << Slurp(dir / "fusion.log");
}

}  // namespace
}  // namespace tcap
