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
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/recording/recording_reader.h"

#include "tests/orchestration/process/process_test_util.h"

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

/// Kills the node whose command line matches (pgrep -f), e.g. "tcap-edge-sim --camera 2 ".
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
  std::this_thread::sleep_for(std::chrono::seconds(8));  // 6 s to the start, then ~50 frames
  KillNode(r, "tcap-edge-sim --camera 2 ");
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
  KillNode(r, "tcap-fusion-sim ");
  ASSERT_EQ(testing_process::WaitExit(r.pid, std::chrono::seconds(90)), 0);
  std::ifstream in(r.dir / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(Node(summary, "fusion")["restarts"], 1);
  EXPECT_EQ(Node(summary, "fusion")["exit_code"], 0);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(Node(summary, "edge-" + std::to_string(c))["restarts"], 0);
  // The restarted fusion node picks the rig up again and runs to its last frame.
  EXPECT_TRUE(std::filesystem::exists(r.dir / "out" / "keypoints3d" / "000149.json"));
  EXPECT_GT(summary["fusion"]["frames"].get<int>(), 40);
  // Nothing fusion accepted is lost: the restarted node records beside its predecessor
  // (run.1.tcaprec) instead of truncating run.tcaprec, and every frame it wrote is recorded.
  std::set<std::int64_t> recorded;
  for (const char* name : {"run.tcaprec", "run.1.tcaprec"}) {
    ASSERT_TRUE(std::filesystem::exists(r.dir / "out" / name)) << name;
    for (const RecordedSkeletons& s : RecordingReader((r.dir / "out" / name).string()).Skeletons())
      recorded.insert(s.frame_id);
  }
  for (const auto& file : std::filesystem::directory_iterator(r.dir / "out" / "keypoints3d"))
    EXPECT_TRUE(recorded.count(std::stoll(file.path().stem().string()))) << file.path();
  std::filesystem::remove_all(r.dir);
}


// The shipped total-capture config (parts: sync, fit: true), 20 frames on a domain of its
// own: the edges publish hand/face parts and fusion writes fitted SMPL-X bodies.
TEST(ClusterRun, SyntheticTotalConfigBootstrapsPartsAndFits) {
  const int domain = 130 + getpid() % 10;  // between the parts tests (100..129) and the monitor tests (150..)
  const auto dir = std::filesystem::temp_directory_path() / ("tcap_cluster_run_total_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream shipped(std::string(TCAP_SOURCE_DIR) + "/orchestration/configs/synthetic-total-6.yaml");
  std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("domain: 0", "domain: " + std::to_string(domain));
  replace("metrics: 127.0.0.1:9464", "metrics: ''");  // parallel tests would race for the port
  std::ofstream(dir / "rig.yaml") << text;
  // The out folder holds an earlier run's recordings (a fusion restart's too) and a file of
  // the user's: the run replaces the recordings and keeps the rest.
  std::filesystem::create_directories(dir / "out");
  for (const char* stale : {"run.tcaprec", "run.1.tcaprec", "run.1.tcaprec.index-part"}) std::ofstream(dir / "out" / stale) << "old";
  std::ofstream(dir / "out" / "notes.txt") << "mine";
  const pid_t pid = testing_process::SpawnLogged({kBin + "/tcap", "cluster", "--config", (dir / "rig.yaml").string(),
                                                  "--out", (dir / "out").string(), "--frames", "20"},
                                                 (dir / "cluster.log").string());
  ASSERT_GT(pid, 0);
  ASSERT_EQ(testing_process::WaitExit(pid, std::chrono::seconds(90)), 0) << (dir / "cluster.log");
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "run.1.tcaprec"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "run.1.tcaprec.index-part"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "notes.txt"));
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "run.tcaprec"), 100u);  // this run's, not the old 3 bytes
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const nlohmann::json& fusion = summary["fusion"];
  EXPECT_EQ(fusion["frames"], 20);
  EXPECT_GT(fusion["parts_received"].get<long long>(), 0);
  EXPECT_GT(fusion["smpl_frames"].get<long long>(), 0);
  EXPECT_GT(fusion["fitted_bodies"].get<long long>(), 0);
  int smpl_files = 0;
  if (std::filesystem::exists(dir / "out" / "smpl"))
    for (const auto& f : std::filesystem::directory_iterator(dir / "out" / "smpl")) smpl_files += f.path().extension() == ".json";
  EXPECT_GT(smpl_files, 0);
  ASSERT_EQ(summary["nodes"].size(), 7u);  // fusion and the scenario's 6 edges
  for (int c = 0; c < 6; ++c) {
    const nlohmann::json edge = Node(summary, "edge-" + std::to_string(c));
    EXPECT_EQ(edge["exit_code"], 0) << c;
    EXPECT_EQ(edge["summary"]["parts_mode"], "sync") << c;
    EXPECT_GT(edge["summary"]["parts_published"].get<long long>(), 0) << c;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tcap
