// The distributed runtime end to end on this machine: five tcap-edge processes and one
// tcap-fusion over Cyclone DDS (loopback) replay Shelf. The live output must equal the
// offline pipeline's, its recording must replay to the same output, and a killed edge
// must cost only that camera's views.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/io/keypoints3d_io.h"
#include "fusion/association/four_d_associator.h"
#include "orchestration/process/replay.h"
#include "orchestration/security/security_init.h"
#include "tests/orchestration/process/process_test_util.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";
const std::string kBin = TCAP_BIN_DIR;

using testing_process::SpawnLogged;
using testing_process::WaitExit;

using testing_process::Slurp;

struct Cluster {
  std::filesystem::path dir;
  pid_t fusion = -1;
  std::vector<pid_t> edges;
};

/// `--security DIR/<node>` when the cluster is secured (`security` not empty).
std::vector<std::string> SecurityFlags(const std::filesystem::path& security, const std::string& node) {
  if (security.empty()) return {};
  return {"--security", (security / node).string()};
}

/// Starts fusion and one edge per Shelf camera on a DDS domain of this test process alone
/// (`domain_base` keeps the tests apart when ctest runs them at once). With `secured`, every
/// node runs with DDS Security from files `tcap security init` would write for the rig, and
/// the run is paced (fusion --recorded, edges --paced: every frame whole, however loaded the
/// machine is), so its output is the offline pipeline's exactly.
Cluster StartCluster(const std::string& name, int domain_base, double fps, double deadline_ms, bool secured = false) {
  Cluster c;
  c.dir = std::filesystem::temp_directory_path() / ("tcap_cluster_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(c.dir);
  std::filesystem::create_directories(c.dir);
  const int domain_id = domain_base + getpid() % 15;
  const std::string domain = std::to_string(domain_id);
  std::filesystem::path security;
  if (secured) {
    ClusterConfig rig;
    for (int cam = 0; cam < 5; ++cam) rig.cameras.push_back({std::to_string(cam), "localhost", {}});
    security = c.dir / "security";
    security::WriteRigSecurity(security::RigGrants(rig), domain_id, security.string());
  }
  const std::string calibration = kShelf + "/calibration.json";
  std::vector<std::string> fusion_args = {
      kBin + "/tcap-fusion", "--calibration", calibration, "--out", (c.dir / "out").string(), "--frames", "301",
      "--deadline-ms", std::to_string(deadline_ms), "--idle-timeout", "10", "--record", (c.dir / "run.tcaprec").string(),
      "--domain", domain};
  for (auto& f : SecurityFlags(security, "fusion")) fusion_args.push_back(f);
  if (secured) fusion_args.push_back("--recorded");
  c.fusion = SpawnLogged(fusion_args, (c.dir / "fusion.log").string());
  // Edges load OpenCV's video stack (~0.7 s each) before their clocks start.
  const auto start = std::chrono::system_clock::now() + std::chrono::seconds(6);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
  for (int cam = 0; cam < 5; ++cam) {
    std::vector<std::string> args = {kBin + "/tcap-edge", "--camera", std::to_string(cam), "--calibration", calibration,
                                     "--detections", kShelf + "/detection", "--fps", std::to_string(fps), "--start-at-ns",
                                     start_ns, "--domain", domain};
    for (auto& f : SecurityFlags(security, "edge-" + std::to_string(cam))) args.push_back(f);
    if (secured) args.push_back("--paced");
    // Live: an edge that a loaded machine stalls sends its frames late instead of shedding
    // them (the overload policy has tests of its own); the deadline then decides.
    else args.insert(args.end(), {"--max-lag-ms", "60000"});
    c.edges.push_back(SpawnLogged(args, (c.dir / ("edge" + std::to_string(cam) + ".log")).string()));
  }
  return c;
}

std::vector<std::vector<Skeleton3D>> ReadOutput(const std::filesystem::path& keypoints) {
  return ReadKeypoints3DFolder(keypoints.string(), 301);
}

double MaxDifference(const std::vector<std::vector<Skeleton3D>>& a, const std::vector<std::vector<Skeleton3D>>& b) {
  double worst = 0;
  for (size_t f = 0; f < a.size(); ++f) {
    if (a[f].size() != b[f].size()) return 1e9;
    for (size_t p = 0; p < a[f].size(); ++p) {
      if (a[f][p].id != b[f][p].id) return 1e9;
      worst = std::max(worst, (a[f][p].joints - b[f][p].joints).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

/// The offline pipeline's output on Shelf's detections.
std::vector<std::vector<Skeleton3D>> OfflineShelf() {
  const std::vector<Camera> cameras = LoadCalibration(kShelf + "/calibration.json");
  const auto frames = LoadDetectionSequence(kShelf + "/detection", cameras);
  FourDAssociator offline(cameras, Body25Layout());
  std::vector<std::vector<Skeleton3D>> expected;
  for (const auto& f : frames) expected.push_back(offline.Process(f));
  return expected;
}

/// Waits for the cluster's nodes and returns fusion's output, every frame complete.
std::vector<std::vector<Skeleton3D>> FinishedOutput(const Cluster& c) {
  for (size_t e = 0; e < c.edges.size(); ++e)
    EXPECT_EQ(WaitExit(c.edges[e], std::chrono::seconds(90)), 0) << Slurp(c.dir / ("edge" + std::to_string(e) + ".log"));
  EXPECT_EQ(WaitExit(c.fusion, std::chrono::seconds(60)), 0) << Slurp((c.dir / "fusion.log").string());
  const std::string log = Slurp((c.dir / "fusion.log").string());
  EXPECT_NE(log.find("frames: frames 301, complete_frames 301,"), std::string::npos) << log;
  return ReadOutput(c.dir / "out" / "keypoints3d");
}

TEST(ClusterDds, ShelfOverDdsEqualsTheOfflinePipelineAndItsRecordingReplaysExactly) {
  // 30 fps: keep-last 4 per camera covers a fusion stalled 130 ms by a loaded machine.
  Cluster c = StartCluster("equal", 201, 30, 5000);
  ASSERT_GT(c.fusion, 0);
  // Every frame, and the offline pipeline's result on the same detections. Samples travel
  // as float on the wire, so positions agree to the JSON's precision, not bit for bit.
  const auto live = FinishedOutput(c);
  ASSERT_EQ(live.size(), 301u);
  EXPECT_LT(MaxDifference(live, OfflineShelf()), 1e-4);

  // The recording of the live run replays to exactly the live output.
  ReplayArgs replay;
  replay.recording = (c.dir / "run.tcaprec").string();
  replay.out = (c.dir / "replayed").string();
  std::ostringstream out, err;
  ASSERT_EQ(RunReplay(replay, out, err), 0) << err.str();
  EXPECT_EQ(MaxDifference(ReadOutput(c.dir / "replayed" / "keypoints3d"), live), 0.0);
  std::filesystem::remove_all(c.dir);
}

// The same rig with DDS Security on every node (authenticated, access-controlled,
// AES-GCM-encrypted): the same output as the unsecured run, i.e. the offline pipeline's.
TEST(ClusterDds, SecuredShelfOverDdsGivesTheSameOutput) {
  Cluster c = StartCluster("secured", 186, 100, 1000, true);
  ASSERT_GT(c.fusion, 0);
  const auto live = FinishedOutput(c);
  ASSERT_EQ(live.size(), 301u);
  EXPECT_LT(MaxDifference(live, OfflineShelf()), 1e-4);
  std::filesystem::remove_all(c.dir);
}

TEST(ClusterDds, AKilledEdgeCostsOnlyItsViewsAndEveryFrameStillComesOut) {
  Cluster c = StartCluster("kill", 216, 30, 100);  // 30 fps, as the equality test
  ASSERT_GT(c.fusion, 0);
  std::this_thread::sleep_for(std::chrono::seconds(8));  // 6 s to the common start, then ~60 frames
  kill(c.edges[2], SIGKILL);
  for (size_t e = 0; e < c.edges.size(); ++e) {
    const int rc = WaitExit(c.edges[e], std::chrono::seconds(60));
    if (e != 2) {
      EXPECT_EQ(rc, 0) << "edge " << e;
    }
  }
  ASSERT_EQ(WaitExit(c.fusion, std::chrono::seconds(60)), 0) << Slurp((c.dir / "fusion.log").string());
  const std::string log = Slurp((c.dir / "fusion.log").string());
  EXPECT_NE(log.find("frames: frames 301,"), std::string::npos) << log;
  const auto live = ReadOutput(c.dir / "out" / "keypoints3d");
  ASSERT_EQ(live.size(), 301u);  // no frame lost, none blocked
  // Camera 2's row of the delivery table: received < 301 and the rest missing.
  std::istringstream table(log.substr(log.find("\n2 ")));
  std::string name;
  long received = 0, late = 0, missing = 0;
  table >> name >> received >> late >> missing;
  EXPECT_EQ(name, "2");
  EXPECT_GT(received, 30);
  EXPECT_LT(received, 280);
  EXPECT_EQ(received + missing, 301);
  for (const auto& people : std::vector<std::vector<Skeleton3D>>(live.end() - 50, live.end()))
    EXPECT_GE(people.size(), 2u);  // four cameras still track the two actors
  std::filesystem::remove_all(c.dir);
}

}  // namespace
}  // namespace tcap
