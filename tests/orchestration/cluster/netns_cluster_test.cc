// Multi-host: fusion and 8 edges, each in its own network namespace joined by veth pairs to
// a bridge (all made and removed here), DDS discovery over unicast peers only, and one
// edge's link cut and restored mid-run. Needs root (CAP_NET_ADMIN); skipped, and says so,
// without it. Traffic stays inside the namespaces this test creates.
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

#include "tests/orchestration/process/process_test_util.h"

namespace tcap {
namespace {

const std::string kBin = TCAP_BIN_DIR;
constexpr int kEdges = 8;

bool Sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

class NetnsCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = std::to_string(getpid() % 100000);
    if (geteuid() != 0 || !Sh("ip netns add tc" + tag_ + "probe")) {
      GTEST_SKIP() << "needs root and `ip netns` (CAP_NET_ADMIN) to build the multi-host rig; skipped";
    }
    Sh("ip netns del tc" + tag_ + "probe");
    hub_ = "tc" + tag_ + "h";
    ASSERT_TRUE(Sh("ip netns add " + hub_));
    made_.push_back(hub_);
    ASSERT_TRUE(Sh("ip -n " + hub_ + " link add br0 type bridge && ip -n " + hub_ + " link set br0 up"));
    for (int i = 0; i <= kEdges; ++i) {
      const std::string ns = Host(i), veth = Veth(i);
      ASSERT_TRUE(Sh("ip netns add " + ns));
      made_.push_back(ns);
      ASSERT_TRUE(Sh("ip -n " + hub_ + " link add " + veth + " type veth peer name eth0 netns " + ns));
      ASSERT_TRUE(Sh("ip -n " + hub_ + " link set " + veth + " master br0 up"));
      ASSERT_TRUE(Sh("ip -n " + ns + " addr add " + Address(i) + "/24 dev eth0 && ip -n " + ns +
                     " link set eth0 up && ip -n " + ns + " link set lo up"));
    }
    dir_ = std::filesystem::temp_directory_path() / ("tcap_netns_" + tag_);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    for (pid_t p : pids_) {  // only children still running: a reaped pid may be reused
      if (p > 0 && waitpid(p, nullptr, WNOHANG) == 0) kill(p, SIGKILL), waitpid(p, nullptr, 0);
    }
    for (const auto& ns : made_) Sh("ip netns del " + ns);
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  /// Host 0 is fusion, hosts 1..8 the edges.
  std::string Host(int i) const { return "tc" + tag_ + "n" + std::to_string(i); }
  std::string Veth(int i) const { return "v" + tag_ + "n" + std::to_string(i); }
  static std::string Address(int i) { return "10.213.0." + std::to_string(i + 1); }

  pid_t SpawnIn(int host, std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), {"/usr/sbin/ip", "netns", "exec", Host(host)});
    if (!std::filesystem::exists(args[0])) args[0] = "/sbin/ip";
    const pid_t pid = testing_process::SpawnLogged(std::move(args), log);
    pids_.push_back(pid);
    return pid;
  }

  std::string tag_, hub_;
  std::vector<std::string> made_;
  std::vector<pid_t> pids_;
  std::filesystem::path dir_;
};

TEST_F(NetnsCluster, EightEdgesOnTheirOwnHostsOverUnicastSurviveALinkCut) {
  std::string peers;
  for (int i = 0; i <= kEdges; ++i) peers += (i ? "," : "") + Address(i);
  const std::vector<std::string> rig = {"--synthetic-cameras", std::to_string(kEdges), "--synthetic-people", "3",
                                        "--synthetic-frames",  "200",                 "--fps",              "25",
                                        "--dds-config",        "lan-unicast",         "--peers",            peers};
  std::vector<std::string> fusion = {kBin + "/tcap-fusion-sim", "--out", (dir_ / "out").string(), "--frames", "200",
                                     "--deadline-ms", "100", "--idle-timeout", "10", "--summary",
                                     (dir_ / "fusion.json").string()};
  fusion.insert(fusion.end(), rig.begin(), rig.end());
  const pid_t fusion_pid = SpawnIn(0, fusion, (dir_ / "fusion.log").string());
  const auto start = std::chrono::system_clock::now() + std::chrono::seconds(4);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
  std::vector<pid_t> edges;
  for (int c = 0; c < kEdges; ++c) {
    std::vector<std::string> edge = {kBin + "/tcap-edge-sim", "--camera", std::to_string(c), "--start-at-ns", start_ns};
    edge.insert(edge.end(), rig.begin(), rig.end());
    edges.push_back(SpawnIn(c + 1, edge, (dir_ / ("edge" + std::to_string(c) + ".log")).string()));
  }
  // Cut camera 3's link for two seconds, about two seconds into the run.
  std::this_thread::sleep_until(start + std::chrono::seconds(2));
  ASSERT_TRUE(Sh("ip -n " + hub_ + " link set " + Veth(4) + " down"));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_TRUE(Sh("ip -n " + hub_ + " link set " + Veth(4) + " up"));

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
