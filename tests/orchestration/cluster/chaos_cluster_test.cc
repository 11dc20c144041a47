// The chaos run: fusion and 6 edges on hosts of their own (netns_rig.h), DDS over unicast
// peers, while a seeded schedule (chaos_schedule.h) SIGKILLs edges and restarts them on the
// rig's schedule, SIGKILLs fusion and restarts it as `tcap cluster` does (same flags: it
// records beside its predecessor), and cuts edge links. Then every frame fusion wrote must
// be in a recording, skeletons and detections, and the clean run's counts must match its
// file. Needs root; skipped without it. scripts/chaos.sh runs it longer, with a report.
//   TCAP_CHAOS_SEED (default: the time), TCAP_CHAOS_FRAMES (250), TCAP_CHAOS_EDGES (6),
//   TCAP_CHAOS_KEEP (a folder to keep the run in)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/recording/recording_reader.h"

#include "tests/orchestration/cluster/chaos_schedule.h"
#include "tests/orchestration/cluster/netns_rig.h"

namespace tcap {
namespace {

using testing_chaos::ChaosEvent;
const std::string kBin = TCAP_BIN_DIR;
constexpr int kFps = 25;

long long EnvNumber(const char* name, long long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::stoll(v) : fallback;
}

/// What one fusion run left: its recording, read back.
struct FusionRun {
  std::filesystem::path recording;
  std::set<std::int64_t> skeleton_frames, detection_frames;
  std::map<int, std::int64_t> detections_per_camera;
  std::size_t warnings = 0;
  bool scanned = false;
};

/// The recording fusion's --record PATH became in each run: PATH, then PATH's stem.N.
std::vector<std::filesystem::path> Recordings(const std::filesystem::path& first, int runs) {
  std::vector<std::filesystem::path> paths = {first};
  for (int n = 1; n < runs; ++n)
    paths.push_back(first.parent_path() / (first.stem().string() + "." + std::to_string(n) + first.extension().string()));
  return paths;
}

/// Reads a run's recording; a file that does not open fails the test with the reader's error.
FusionRun ReadRun(const std::filesystem::path& path) {
  FusionRun run;
  run.recording = path;
  try {
    const RecordingReader reader(path.string());
    run.warnings = reader.warnings().size();
    run.scanned = !reader.used_index();
    for (const std::string& w : reader.warnings()) std::printf("chaos:   %s: %s\n", path.filename().c_str(), w.c_str());
    for (const RecordedSampleInfo& s : reader.Samples()) {
      if (s.kind == RecordedSampleKind::kSkeletons) run.skeleton_frames.insert(s.frame_id);
      if (s.kind != RecordedSampleKind::kBodyDetections) continue;
      run.detection_frames.insert(s.frame_id);
      ++run.detections_per_camera[s.camera_index];
    }
    // Every payload decodes, not only the index.
    EXPECT_EQ(reader.Skeletons().size(), run.skeleton_frames.size()) << path << ": a frame's skeletons recorded twice";
    EXPECT_EQ(reader.DetectionsByFrame().size(), run.detection_frames.size()) << path;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "a fusion run's recording does not open: " << e.what();
  }
  return run;
}

class ChaosCluster : public testing_netns::NetnsRig {
 protected:
  ChaosCluster() : NetnsRig(static_cast<int>(EnvNumber("TCAP_CHAOS_EDGES", 6))) {}
  /// TCAP_CHAOS_KEEP=DIR keeps the run's logs, outputs and recordings there.
  void TearDown() override {
    const char* keep = std::getenv("TCAP_CHAOS_KEEP");
    if (keep && *keep && !dir_.empty() && std::filesystem::exists(dir_))
      std::filesystem::copy(dir_, keep, std::filesystem::copy_options::recursive |
                                            std::filesystem::copy_options::overwrite_existing);
    NetnsRig::TearDown();
  }

  std::vector<std::string> RigFlags() const {
    return {"--synthetic-cameras", std::to_string(edges_), "--synthetic-people", "3", "--synthetic-frames",
            std::to_string(frames_), "--fps", std::to_string(kFps), "--dds-config", "lan-unicast", "--peers", Peers()};
  }
  /// Fusion's command line, the same for every run (as the supervisor restarts it).
  std::vector<std::string> FusionArgs() const {
    std::vector<std::string> a = {kBin + "/tcap-fusion-sim", "--out", (dir_ / "out").string(), "--record",
                                  (dir_ / "out" / "run.tcaprec").string(), "--frames", std::to_string(frames_),
                                  "--deadline-ms", "100", "--idle-timeout", "20", "--summary",
                                  (dir_ / "fusion.json").string()};
    for (auto& f : RigFlags()) a.push_back(f);
    return a;
  }
  /// Edge c's command line; never skipping frames for lag, so only the chaos loses frames.
  std::vector<std::string> EdgeArgs(int c) const {
    std::vector<std::string> a = {kBin + "/tcap-edge-sim", "--camera", std::to_string(c), "--start-at-ns",
                                  std::to_string(start_ns_), "--max-lag-ms", "60000"};
    for (auto& f : RigFlags()) a.push_back(f);
    return a;
  }
  pid_t StartFusion() {
    return SpawnIn(0, FusionArgs(), (dir_ / ("fusion." + std::to_string(fusion_runs_++) + ".log")).string());
  }
  pid_t StartEdge(int c) {
    return SpawnIn(c + 1, EdgeArgs(c), (dir_ / ("edge" + std::to_string(c) + "." + std::to_string(++edge_starts_) + ".log")).string());
  }
  static void Kill(pid_t pid) {
    kill(pid, SIGKILL);
    testing_process::WaitExit(pid, std::chrono::seconds(10));
  }

  /// Carries out one event; counts it.
  void Do(const ChaosEvent& e) {
    using Kind = ChaosEvent::Kind;
    ++done_[e.kind];
    switch (e.kind) {
      case Kind::kKillEdge: Kill(edge_pids_[e.edge]); break;
      case Kind::kRestartEdge: edge_pids_[e.edge] = StartEdge(e.edge); break;
      case Kind::kKillFusion: Kill(fusion_pid_); break;
      case Kind::kRestartFusion: fusion_pid_ = StartFusion(); break;
      case Kind::kCutLink: EXPECT_TRUE(SetLink(e.edge + 1, false)); break;
      case Kind::kRestoreLink: EXPECT_TRUE(SetLink(e.edge + 1, true)); break;
    }
  }

  /// Starts the rig 5 s ahead, runs the schedule against the rig's clock, waits for the end.
  void RunChaos(const std::vector<ChaosEvent>& events) {
    fusion_pid_ = StartFusion();
    const auto start = std::chrono::system_clock::now() + std::chrono::seconds(5);
    start_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count();
    for (int c = 0; c < edges_; ++c) edge_pids_.push_back(StartEdge(c));
    for (const ChaosEvent& e : events) {
      std::this_thread::sleep_until(start + std::chrono::milliseconds(static_cast<long long>(e.at_s * 1000)));
      std::printf("chaos: t=%6.2f s  %s\n", e.at_s, testing_chaos::Describe(e).c_str());
      std::fflush(stdout);  // a long run reports as it goes
      Do(e);
    }
    const auto timeout = std::chrono::seconds(frames_ / kFps + 90);
    for (pid_t e : edge_pids_) testing_process::WaitExit(e, timeout);
    fusion_exit_ = testing_process::WaitExit(fusion_pid_, std::chrono::seconds(60));
  }

  /// Every fusion run's recording opens (a), every frame with output is recorded (b), the
  /// clean run's counts are its file's (c), the last run reaches the end without a gap (d).
  void CheckRecordings();

  int frames_ = static_cast<int>(EnvNumber("TCAP_CHAOS_FRAMES", 250));
  long long start_ns_ = 0;
  pid_t fusion_pid_ = -1;
  int fusion_exit_ = -1, fusion_runs_ = 0, edge_starts_ = 0;
  std::vector<pid_t> edge_pids_;
  std::map<ChaosEvent::Kind, int> done_;
};

/// Frame ids of the keypoints3d/NNNNNN.json files fusion wrote, every run's.
std::set<std::int64_t> OutputFrames(const std::filesystem::path& out) {
  std::set<std::int64_t> frames;
  for (const auto& file : std::filesystem::directory_iterator(out / "keypoints3d"))
    frames.insert(std::stoll(file.path().stem().string()));
  return frames;
}

/// (b): each frame with a keypoints file has, in one run's recording, its skeletons and at
/// least one camera's detections. Returns how many do not.
int UnrecordedOutputs(const std::set<std::int64_t>& output, const std::vector<FusionRun>& runs) {
  int unrecorded = 0;
  for (std::int64_t f : output) {
    const bool recorded = std::any_of(runs.begin(), runs.end(), [&](const FusionRun& r) {
      return r.skeleton_frames.count(f) && r.detection_frames.count(f);
    });
    if (!recorded) ADD_FAILURE() << "frame " << f << " has a keypoints3d file but no skeletons and detections in a recording";
    unrecorded += !recorded;
  }
  return unrecorded;
}

/// (c): the clean run's summary against its recording: one skeletons record per frame it
/// assembled, and per camera as many detection records as samples it accepted. Returns
/// whether they agree.
bool CountsAgree(const nlohmann::json& summary, const FusionRun& run, int cameras) {
  bool agree = summary["frames"].get<std::int64_t>() == static_cast<std::int64_t>(run.skeleton_frames.size());
  EXPECT_TRUE(agree) << "summary frames " << summary["frames"] << ", recorded " << run.skeleton_frames.size();
  for (int c = 0; c < cameras; ++c) {
    const std::int64_t accepted = summary["cameras"][c]["received"].get<std::int64_t>();
    const auto it = run.detections_per_camera.find(c);
    const std::int64_t recorded = it == run.detections_per_camera.end() ? 0 : it->second;
    std::printf("chaos:   camera %d: accepted %lld, recorded %lld, missing %lld, late %lld, out of window %lld\n", c,
                static_cast<long long>(accepted), static_cast<long long>(recorded),
                summary["cameras"][c]["missing"].get<long long>(), summary["cameras"][c]["late"].get<long long>(),
                summary["cameras"][c]["out_of_window"].get<long long>());
    EXPECT_EQ(accepted, recorded) << "camera " << c << ": accepted samples against detection records";
    agree &= accepted == recorded;
  }
  return agree;
}

/// (d): the last run has the final frame and every frame from its first on (edges were
/// killed and cut after it started, but never half of them at once).
void ExpectNoGapToTheEnd(const FusionRun& last, int frames) {
  ASSERT_FALSE(last.skeleton_frames.empty()) << "the last fusion run recorded no frame";
  EXPECT_TRUE(last.skeleton_frames.count(frames - 1)) << "the last fusion run did not reach frame " << frames - 1;
  const std::int64_t first = *last.skeleton_frames.begin();
  std::vector<std::int64_t> gaps;
  for (std::int64_t f = first; f < frames; ++f)
    if (!last.skeleton_frames.count(f)) gaps.push_back(f);
  if (!gaps.empty()) ADD_FAILURE() << gaps.size() << " frames after " << first << " never came out, the first " << gaps[0];
  std::printf("chaos: last fusion run: frames %lld..%d, %zu of them missing\n", static_cast<long long>(first),
              frames - 1, gaps.size());
}

void PrintRun(std::size_t i, const FusionRun& r, bool last) {
  long long detections = 0;
  for (const auto& [camera, n] : r.detections_per_camera) detections += n;
  std::printf("chaos: fusion run %zu (%s, %s, %s, %zu warnings): %zu frames recorded (%lld..%lld), %lld detection records\n",
              i, r.recording.filename().c_str(), last ? "exited" : "SIGKILLed", r.scanned ? "read by scanning" : "indexed",
              r.warnings, r.skeleton_frames.size(),
              r.skeleton_frames.empty() ? -1LL : static_cast<long long>(*r.skeleton_frames.begin()),
              r.skeleton_frames.empty() ? -1LL : static_cast<long long>(*r.skeleton_frames.rbegin()), detections);
}

void ChaosCluster::CheckRecordings() {
  std::vector<FusionRun> runs;
  for (const auto& path : Recordings(dir_ / "out" / "run.tcaprec", fusion_runs_)) {
    ASSERT_TRUE(std::filesystem::exists(path)) << path << ": a fusion run left no recording";
    runs.push_back(ReadRun(path));  // (a)
    PrintRun(runs.size() - 1, runs.back(), static_cast<int>(runs.size()) == fusion_runs_);
  }
  ASSERT_FALSE(HasFailure()) << "a recording did not open";
  const std::set<std::int64_t> output = OutputFrames(dir_ / "out");
  const int unrecorded = UnrecordedOutputs(output, runs);
  std::printf("chaos: frames written (keypoints3d, all runs): %zu of %d; recorded with skeletons and detections: %zu\n",
              output.size(), frames_, output.size() - unrecorded);
  const nlohmann::json summary = testing_process::ReadJson(dir_ / "fusion.json");
  std::printf("chaos: clean fusion run: %lld frames accepted\n", summary["frames"].get<long long>());
  const bool agree = CountsAgree(summary, runs.back(), edges_);
  ExpectNoGapToTheEnd(runs.back(), frames_);
  std::printf("chaos: every accepted frame recorded: %s\n", unrecorded == 0 && agree ? "yes" : "no");
}

TEST_F(ChaosCluster, EveryFrameFusionAcceptedIsRecordedThroughKillsAndCuts) {
  const auto seed = static_cast<std::uint64_t>(
      EnvNumber("TCAP_CHAOS_SEED", std::chrono::system_clock::now().time_since_epoch().count() % 1000000));
  const std::vector<ChaosEvent> events = testing_chaos::ChaosSchedule({edges_, 1.0 * frames_ / kFps}, seed);
  std::printf("chaos: seed %llu (TCAP_CHAOS_SEED=%llu repeats it), %d edges, %d frames at %d fps, %zu events\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed), edges_, frames_, kFps,
              events.size());
  RunChaos(events);
  using Kind = ChaosEvent::Kind;
  std::printf("chaos: done: %d edge kills, %d edge restarts, %d fusion kills, %d fusion restarts, %d link cuts, %d restores\n",
              done_[Kind::kKillEdge], done_[Kind::kRestartEdge], done_[Kind::kKillFusion], done_[Kind::kRestartFusion],
              done_[Kind::kCutLink], done_[Kind::kRestoreLink]);
  ASSERT_EQ(fusion_exit_, 0) << "the last fusion run did not finish cleanly; see " << dir_ / "fusion.*.log";
  CheckRecordings();
}

// The schedule itself (no root needed): one seed, one schedule; every kill and cut ends
// in its restart or restore; never half of the edges out at once.
TEST(ChaosSchedule, IsTheSeedsAndKeepsMostEdgesIn) {
  const testing_chaos::ChaosPlan plan{6, 120};
  const auto events = testing_chaos::ChaosSchedule(plan, 42);
  ASSERT_EQ(events.size(), testing_chaos::ChaosSchedule(plan, 42).size());
  for (size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].at_s, testing_chaos::ChaosSchedule(plan, 42)[i].at_s);
  using Kind = ChaosEvent::Kind;
  std::map<Kind, int> count;
  std::vector<int> out(plan.edges, 0);
  int out_now = 0;
  for (const ChaosEvent& e : events) {
    ++count[e.kind];
    EXPECT_GE(e.at_s, 0);
    EXPECT_LT(e.at_s, plan.seconds);
    if (e.edge < 0) continue;
    const bool goes = e.kind == Kind::kKillEdge || e.kind == Kind::kCutLink;
    out[e.edge] += goes ? 1 : -1;
    out_now += goes ? 1 : -1;
    EXPECT_GE(out[e.edge], 0);
    EXPECT_LE(out[e.edge], 1) << "edge " << e.edge << " out twice at once";
    EXPECT_LT(2 * out_now, plan.edges) << "at " << e.at_s << " s";
  }
  EXPECT_EQ(count[Kind::kKillFusion], 3);
  EXPECT_EQ(count[Kind::kRestartFusion], 3);
  EXPECT_EQ(count[Kind::kKillEdge], count[Kind::kRestartEdge]);
  EXPECT_EQ(count[Kind::kCutLink], count[Kind::kRestoreLink]);
  EXPECT_GE(count[Kind::kKillEdge], 20);  // 2 or 3 per 10 s
  EXPECT_GE(count[Kind::kCutLink], 20);   // 2 per 10 s
}

}  // namespace
}  // namespace tcap
