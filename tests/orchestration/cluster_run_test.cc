// `tcap cluster` end to end on a small synthetic rig: the supervisor brings back a killed
// edge (it rejoins the rig's schedule) and a killed fusion node (the edges carry on).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/orchestration/process_test_util.h"

namespace tcap {
namespace {

const std::string kBin = TCAP_BIN_DIR;

struct ClusterProcess {
  std::filesystem::path dir;
  int domain;
  pid_t pid;
};

/// Starts `tcap cluster` on a 4-camera synthetic rig (6 s at 25 fps), on a domain of its own.
ClusterProcess StartCluster(const std::string& name, int domain_base) {
  ClusterProcess r;
  r.domain = domain_base + getpid() % 10;
  r.dir = std::filesystem::temp_directory_path() / ("tcap_cluster_run_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(r.dir);
  std::filesystem::create_directories(r.dir);
  std::ofstream(r.dir / "rig.yaml") << "name: test-" << name << "\nfps: 25\nframes: 150\n"
                                    << "rig: {synthetic: {cameras: 4, people: 2, seed: 5}}\n"
                                    << "fusion: {deadline_ms: 100, metrics: ''}\n"
                                    << "dds: {domain: " << r.domain << ", config: loopback}\n";
  r.pid = testing_process::SpawnLogged({kBin + "/tcap", "cluster", "--config", (r.dir / "rig.yaml").string(), "--out",
                                        (r.dir / "out").string()},
                                       (r.dir / "cluster.log").string());
  return r;
}

/// Kills the node whose command line matches (pgrep -f), e.g. "tcap-edge --camera 2 ".
void KillNode(const ClusterProcess& r, const std::string& program_and_args) {
  const std::string cmd = "pkill -KILL -f '" + program_and_args + ".*--domain " + std::to_string(r.domain) + "( |$)'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

nlohmann::json Node(const nlohmann::json& summary, const std::string& name) {
  for (const auto& n : summary["nodes"])
    if (n["name"] == name) return n;
  return {};
}

TEST(ClusterRun, AKilledEdgeIsRestartedAndRejoins) {
  ClusterProcess r = StartCluster("edge", 232 - 30);
  ASSERT_GT(r.pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(5));  // 3 s to the start, then ~50 frames
  KillNode(r, "tcap-edge --camera 2 ");
  ASSERT_EQ(testing_process::WaitExit(r.pid, std::chrono::seconds(90)), 0);
  std::ifstream in(r.dir / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(Node(summary, "edge-2")["restarts"], 1);
  EXPECT_EQ(Node(summary, "edge-2")["exit_code"], 0);
  EXPECT_EQ(summary["fusion"]["frames"], 150);  // every frame, none blocked
  const auto& cam2 = summary["fusion"]["cameras"][2];
  EXPECT_GT(cam2["missing"].get<int>(), 0);   // the frames while it was down
  EXPECT_GT(cam2["received"].get<int>(), 60);  // before the kill and after it rejoined
  EXPECT_EQ(cam2["received"].get<int>() + cam2["missing"].get<int>(), 150);
  std::filesystem::remove_all(r.dir);
}

TEST(ClusterRun, AKilledFusionIsRestartedAndTheEdgesCarryOn) {
  ClusterProcess r = StartCluster("fusion", 232 - 20);
  ASSERT_GT(r.pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(5));
  KillNode(r, "tcap-fusion ");
  ASSERT_EQ(testing_process::WaitExit(r.pid, std::chrono::seconds(90)), 0);
  std::ifstream in(r.dir / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(Node(summary, "fusion")["restarts"], 1);
  EXPECT_EQ(Node(summary, "fusion")["exit_code"], 0);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(Node(summary, "edge-" + std::to_string(c))["restarts"], 0);
  // The restarted fusion node picks the rig up again and runs to its last frame.
  EXPECT_TRUE(std::filesystem::exists(r.dir / "out" / "keypoints3d" / "000149.json"));
  EXPECT_GT(summary["fusion"]["frames"].get<int>(), 40);
  std::filesystem::remove_all(r.dir);
}

}  // namespace
}  // namespace tcap
