// Multi-host: fusion and 8 edges, each in its own network namespace (netns_rig.h), DDS
// discovery over unicast peers only, and one edge's link cut and restored mid-run. Needs
// root (CAP_NET_ADMIN); skipped, and says so, without it.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/orchestration/cluster/netns_rig.h"

namespace tcap {
namespace {

const std::string kBin = TCAP_BIN_DIR;
constexpr int kEdges = 8;

class NetnsCluster : public testing_netns::NetnsRig {
 protected:
  NetnsCluster() : NetnsRig(kEdges) {}
};

TEST_F(NetnsCluster, EightEdgesOnTheirOwnHostsOverUnicastSurviveALinkCut) {
  const std::string peers = Peers();
  const std::vector<std::string> rig = {"--synthetic-cameras", std::to_string(kEdges), "--synthetic-people", "3",
                                        "--synthetic-frames",  "200",                 "--fps",              "25",
                                        "--dds-config",        "lan-unicast",         "--peers",            peers};
  std::vector<std::string> fusion = {kBin + "/tcap-fusion-sim", "--out", (dir_ / "out").string(), "--frames", "200",
                                     "--deadline-ms", "100", "--idle-timeout", "10", "--summary",
                                     (dir_ / "fusion.json").string()};
  fusion.insert(fusion.end(), rig.begin(), rig.end());
  const pid_t fusion_pid = SpawnIn(0, fusion, (dir_ / "fusion.log").string());
  // Time for nine processes to start and discover each other on a loaded machine.
  const auto start = std::chrono::system_clock::now() + std::chrono::seconds(8);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
  std::vector<pid_t> edges;
  for (int c = 0; c < kEdges; ++c) {
    // No overload shedding (--max-lag-ms): on a loaded machine only the cut may cost frames.
    std::vector<std::string> edge = {kBin + "/tcap-edge-sim", "--camera", std::to_string(c), "--start-at-ns", start_ns,
                                     "--max-lag-ms", "60000"};
    edge.insert(edge.end(), rig.begin(), rig.end());
    edges.push_back(SpawnIn(c + 1, edge, (dir_ / ("edge" + std::to_string(c) + ".log")).string()));
  }
  // Cut camera 3's link for two seconds, about two seconds into the run.
  std::this_thread::sleep_until(start + std::chrono::seconds(2));
  ASSERT_TRUE(SetLink(4, false));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(SetLink(4, true));

  for (pid_t e : edges) testing_process::WaitExit(e, std::chrono::seconds(60));
  ASSERT_EQ(testing_process::WaitExit(fusion_pid, std::chrono::seconds(60)), 0);
  std::ifstream in(dir_ / "fusion.json");
  ASSERT_TRUE(in) << "fusion wrote no summary";
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["frames"], 200);  // nothing blocked on the cut camera
  int total_received = 0;
  for (int c = 0; c < kEdges; ++c) total_received += s["cameras"][c]["received"].get<int>();
  EXPECT_GT(total_received, 7 * 180);  // discovery over unicast worked for every host
  const auto& cut = s["cameras"][3];
  EXPECT_GT(cut["missing"].get<int>() + cut["late"].get<int>(), 10);  // the cut is seen
  EXPECT_GT(cut["received"].get<int>(), 100);  // and the camera is back after it
}

}  // namespace
}  // namespace tcap
