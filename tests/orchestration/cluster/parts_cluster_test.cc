// Hand and face bootstrapping across processes: tcap-fusion (--fit) and three tcap-edge
// processes of the synthetic "handshake" world over Cyclone DDS (loopback), in synchronous
// and pipelined part mode. Fusion must receive the part observations, fit bodies with
// them (smpl JSON), record exactly what the edges would compute offline from the same
// skeletons, and a fusion node that stops answering must never hold an edge back.
//
// DDS domains: 100..129, derived from the PID. The cluster tests with the default topic
// names use 150..231; the DDS unit tests in 1..200 use topic names of their own.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "common/body_model/builtin_model.h"
#include "common/dds/convert.h"
#include "common/recording/recording_reader.h"
#include "edge/node/edge_parts.h"
#include "fusion/output/smpl_writer.h"
#include "synthetic/total_rig_args.h"
#include "tests/orchestration/process/process_test_util.h"

namespace tcap {
namespace {

const std::string kBin = TCAP_BIN_DIR;
constexpr int kCameras = 3;

using testing_process::SpawnLogged;
using testing_process::WaitExit;

using testing_process::ReadJson;
using testing_process::Slurp;

SyntheticTotalArgs World(int frames) {
  SyntheticTotalArgs a;
  a.scenario = "handshake";
  a.frames = frames;
  a.cameras = kCameras;
  return a;
}

struct PartsCluster {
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

/// Fusion with --fit and --record, one edge per camera in `mode`, the common start a few
/// seconds ahead (each process builds the world first), on a domain of this test alone.
PartsCluster StartCluster(const std::string& name, int domain_base, const std::string& mode, int frames) {
  PartsCluster c;
  c.dir = std::filesystem::temp_directory_path() / ("tcap_parts_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(c.dir);
  std::filesystem::create_directories(c.dir);
  const std::string domain = std::to_string(domain_base + getpid() % 10);
  const std::vector<std::string> world = {"--synthetic-total",  "handshake", "--synthetic-cameras",
                                          std::to_string(kCameras), "--synthetic-frames", std::to_string(frames),
                                          "--domain", domain};
  std::vector<std::string> fusion = {kBin + "/tcap-fusion-sim", "--fit", "--out", (c.dir / "out").string(), "--record",
                                     (c.dir / "run.tcaprec").string(), "--frames", std::to_string(frames),
                                     "--idle-timeout", "5", "--summary", (c.dir / "fusion.json").string()};
  fusion.insert(fusion.end(), world.begin(), world.end());
  c.fusion = SpawnLogged(fusion, (c.dir / "fusion.log").string());
  c.start = std::chrono::system_clock::now() + std::chrono::seconds(8);
  const std::string start_ns =
      std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(c.start.time_since_epoch()).count());
  for (int cam = 0; cam < kCameras; ++cam) {
    const std::string id = std::to_string(cam);
    std::vector<std::string> edge = {kBin + "/tcap-edge-sim", "--camera", id, "--parts", mode, "--start-at-ns", start_ns,
                                     "--summary", (c.dir / ("edge" + id + ".json")).string()};
    edge.insert(edge.end(), world.begin(), world.end());
    c.edges.push_back(SpawnLogged(edge, (c.dir / ("edge" + id + ".log")).string()));
  }
  return c;
}

/// `people` as an edge receives them: through the wire (float joints).
std::vector<Skeleton3D> OverTheWire(const std::vector<Skeleton3D>& people) {
  dds::SkeletonsMessage m;
  m.persons = people;
  auto wire = dds::ToWire(m);
  return dds::FromWire(*wire).persons;
}

/// `parts` as fusion receives them from camera `camera`.
std::vector<PartObservation> OverTheWire(int camera, const std::vector<PartObservation>& parts) {
  dds::PartObservationsMessage m;
  m.header.camera_id = camera;
  m.parts = parts;
  auto wire = dds::ToWire(m);
  return dds::FromWire(*wire).parts;
}

bool Same(const PartObservation& a, const PartObservation& b) {
  return a.view == b.view && a.person_id == b.person_id && a.part == b.part && a.box.x == b.box.x &&
         a.box.y == b.box.y && a.box.width == b.box.width && a.box.height == b.box.height &&
         a.keypoints == b.keypoints && a.regressed_pose == b.regressed_pose &&
         a.regressed_orientation == b.regressed_orientation && a.zeta == b.zeta && a.xi == b.xi;
}

struct OfflineCheck {
  int samples = 0;  ///< recorded part samples
  int equal = 0;    ///< of those, equal to the offline bootstrapping of the same frame
  int foreign_ids = 0;  ///< recorded parts of a person the skeletons they came from do not have
};

/// Recomputes every recorded part sample as the edge would have, from the skeletons fusion
/// recorded (through the wire, as the edge got them), and compares.
OfflineCheck CompareWithOffline(const std::filesystem::path& recording, PartMode mode, int frames) {
  const RecordingReader reader(recording.string());
  SkeletonHistory skeletons;
  for (const RecordedSkeletons& s : reader.Skeletons()) skeletons[s.frame_id] = OverTheWire(s.people);
  std::vector<std::unique_ptr<SyntheticTotalSource>> sources;
  std::vector<DetectionHistory> detections;
  for (int c = 0; c < kCameras; ++c) {
    sources.push_back(std::make_unique<SyntheticTotalSource>(World(frames), c));
    detections.push_back(DetectionHistoryOf(sources.back()->detections()));
  }
  const PartBootstrapper bootstrapper(BuiltinBodyModel(), BootstrapOptions{});
  OfflineCheck check;
  for (const RecordedPartObservations& sample : reader.PartObservations()) {
    ++check.samples;
    const int c = sample.camera_index;
    const int64_t f = sample.frame_id;
    const int64_t source_frame = mode == PartMode::kSynchronous ? f : f - 1;
    std::set<int> ids;
    if (skeletons.count(source_frame))
      for (const Skeleton3D& s : skeletons.at(source_frame)) ids.insert(s.id);
    for (const PartObservation& p : sample.parts) check.foreign_ids += !ids.count(p.person_id);
    const Camera& camera = sources[c]->cameras()[c];
    const auto people = EdgePeopleForFrame(mode, camera, f, skeletons, detections[c], 25.0);
    if (!people) continue;
    const std::vector<PartObservation> offline =
        OverTheWire(c, BootstrapEdgeFrame(bootstrapper, camera, c, static_cast<int>(f), *people, *sources[c]));
    bool equal = offline.size() == sample.parts.size();
    for (size_t i = 0; equal && i < offline.size(); ++i) equal = Same(offline[i], sample.parts[i]);
    check.equal += equal;
  }
  return check;
}

/// The checks both part modes share; returns the offline comparison.
OfflineCheck CheckRun(const PartsCluster& c, PartMode mode, int frames) {
  for (int e = 0; e < kCameras; ++e) EXPECT_EQ(WaitExit(c.edges[e], std::chrono::seconds(60)), 0) << c.Logs();
  EXPECT_EQ(WaitExit(c.fusion, std::chrono::seconds(60)), 0) << c.Logs();
  const nlohmann::json fusion = ReadJson(c.dir / "fusion.json");
  EXPECT_EQ(fusion["frames"], frames) << c.Logs();
  EXPECT_EQ(fusion["parts_malformed"], 0);
  EXPECT_GE(fusion["part_samples"].get<int>(), kCameras * (frames - 2)) << c.Logs();
  // About 3.5 observations per view and frame (2 people x 2 hands + face, minus misses).
  EXPECT_GT(fusion["parts_received"].get<int>(), 2 * kCameras * frames) << c.Logs();
  EXPECT_EQ(fusion["smpl_frames"], frames) << c.Logs();
  EXPECT_EQ(fusion["fit_failures"], 0) << c.Logs();
  EXPECT_GT(fusion["fit_hand_views"].get<int>(), frames) << c.Logs();  // the fits used the hands
  int64_t edge_parts = 0;
  for (int e = 0; e < kCameras; ++e) {
    const nlohmann::json edge = ReadJson(c.dir / ("edge" + std::to_string(e) + ".json"));
    EXPECT_EQ(edge["published"], frames);
    EXPECT_GE(edge["frames_bootstrapped"].get<int>(), frames - 2) << c.Logs();
    EXPECT_EQ(edge["frames_bootstrapped"].get<int>() + edge["late_skeletons"].get<int>(), frames);
    edge_parts += edge["parts_published"].get<int64_t>();
  }
  EXPECT_EQ(fusion["parts_received"].get<int64_t>(), edge_parts);  // reliable: everything arrived

  // Every frame's SMPL-X file: both people, with hands.
  std::vector<Eigen::VectorXd> right_hands;
  for (int f = 0; f < frames; ++f) {
    const std::vector<FittedPerson> people = ReadSmplFrame(SmplFramePath((c.dir / "out").string(), f));
    EXPECT_EQ(people.size(), 2u) << "frame " << f;
    for (const FittedPerson& p : people) {
      EXPECT_EQ(p.params.left_hand_pose().size(), 45);
      EXPECT_TRUE(p.params.right_hand_pose().allFinite());
      right_hands.push_back(p.params.right_hand_pose());
    }
  }
  int moved = 0;  // hands fitted to observations change from frame to frame
  for (size_t i = 1; i < right_hands.size(); ++i) moved += (right_hands[i] - right_hands[0]).norm() > 1e-6;
  EXPECT_GT(moved, 0);
  return CompareWithOffline(c.dir / "run.tcaprec", mode, frames);
}

TEST(PartsCluster, SynchronousPartsReachFusionAndEqualTheOfflineBootstrapping) {
  constexpr int kFrames = 30;
  const PartsCluster c = StartCluster("sync", 100, "sync", kFrames);
  ASSERT_GT(c.fusion, 0);
  const OfflineCheck check = CheckRun(c, PartMode::kSynchronous, kFrames);
  EXPECT_GE(check.samples, kCameras * (kFrames - 2));
  EXPECT_EQ(check.equal, check.samples) << c.Logs();  // same skeletons, same frame: bit for bit
  EXPECT_EQ(check.foreign_ids, 0);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(c.dir);
}

TEST(PartsCluster, PipelinedPartsUseThePreviousFramesSkeletons) {
  constexpr int kFrames = 30;
  const PartsCluster c = StartCluster("pipelined", 110, "pipelined", kFrames);
  ASSERT_GT(c.fusion, 0);
  const OfflineCheck check = CheckRun(c, PartMode::kPipelined, kFrames);
  EXPECT_GE(check.samples, kCameras * (kFrames - 2));
  // Frame t - 2's skeletons may not have reached an edge by frame t (then it predicts
  // without motion), so allow a few samples to differ.
  EXPECT_GE(check.equal, check.samples * 9 / 10) << c.Logs();
  EXPECT_EQ(check.foreign_ids, 0);
  for (int e = 0; e < kCameras; ++e) {
    const nlohmann::json edge = ReadJson(c.dir / ("edge" + std::to_string(e) + ".json"));
    EXPECT_EQ(edge["skeleton_wait_max_ms"], 0.0);  // pipelined never waits
  }
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(c.dir);
}

TEST(PartsCluster, SkeletonsThatNeverComeDoNotHoldBackASynchronousEdge) {
  constexpr int kFrames = 75;  // 3 s at 25 fps; fusion dies after about half of it
  const PartsCluster c = StartCluster("late", 120, "sync", kFrames);
  ASSERT_GT(c.fusion, 0);
  std::this_thread::sleep_until(c.start + std::chrono::milliseconds(1500));
  kill(c.fusion, SIGKILL);
  WaitExit(c.fusion, std::chrono::seconds(5));
  for (int e = 0; e < kCameras; ++e) {
    ASSERT_EQ(WaitExit(c.edges[e], std::chrono::seconds(60)), 0) << c.Logs();
    const nlohmann::json edge = ReadJson(c.dir / ("edge" + std::to_string(e) + ".json"));
    EXPECT_EQ(edge["published"], kFrames) << c.Logs();  // every frame's detections still went out
    EXPECT_GT(edge["frames_bootstrapped"].get<int>(), 10) << c.Logs();
    EXPECT_GT(edge["late_skeletons"].get<int>(), 20) << c.Logs();
    EXPECT_EQ(edge["frames_bootstrapped"].get<int>() + edge["late_skeletons"].get<int>(), kFrames);
    // Each wait ends at the 40 ms deadline (plus scheduling slack), never later.
    EXPECT_LT(edge["skeleton_wait_max_ms"].get<double>(), 40.0 + 25.0) << c.Logs();
  }
  std::filesystem::remove_all(c.dir);
}

}  // namespace
}  // namespace tcap
