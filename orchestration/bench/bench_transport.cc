#include "orchestration/bench/bench_transport.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <future>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/config.h"
#include "common/dds/topic.h"
#include "common/metrics/latency.h"
#include "synthetic/world.h"
#include "edge/node/edge_node.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/node/fusion_node.h"
#include "common/metrics/stopwatch.h"

extern char** environ;

namespace tcap {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Fusion keeps up when no more than this many frames ever wait at once: the frame being
/// assembled plus the next one, whose first views may arrive before a slow frame is out.
/// More means fusion fell a whole frame period behind.
constexpr int kKeepingUpPending = 2;
constexpr double kTargetP50Ms = 1.0, kTargetP99Ms = 5.0;  // the issue's aim on loopback

/// One repeat: the DDS run and the in-process pass over the same frames.
struct Repeat {
  FusionRunSummary fusion;
  int64_t edge_dropped = 0;
  double edge_publish_p50_ms = 0;  ///< ToWire + write, slowest camera's median
  double edge_publish_max_ms = 0;  ///< ToWire + write, worst sample of any camera
  LatencySummary in_process;
  double added_p50_ms = 0, added_p99_ms = 0;
};

/// Fusion and one edge per camera in threads of this process, on `domain`.
/// @throws what the nodes throw (DDS errors), after every node thread has ended.
Repeat RunOverDds(const SyntheticWorld& world, const std::vector<std::vector<ViewDetections>>& views,
                  const BenchTransportArgs& args, int domain) {
  dds::ParticipantOptions dds_options;
  dds_options.domain_id = domain;
  dds_options.config = dds::LoopbackConfigXml();
  FusionNodeOptions fusion_options;
  fusion_options.expected_frames = world.frame_count();
  fusion_options.association.frame_rate_hz = args.fps;
  fusion_options.dds = dds_options;
  FusionNode fusion(fusion_options, world.cameras());
  // The rig's common capture start; every node is built (and validated) before any thread
  // starts, so a bad option cannot leave threads running behind an exception.
  const int64_t start_ns = dds::WallClockNs() + static_cast<int64_t>(args.start_delay_s * 1e9);
  std::vector<EdgeNode> edges;
  for (int c = 0; c < world.options().camera_count; ++c) {
    EdgeNodeOptions o;
    o.camera_index = c;
    o.fps = args.fps;
    o.start_wall_ns = start_ns;
    o.linger_s = 2.0;  // local readers acknowledge at once; this only bounds a failure
    o.dds = dds_options;
    edges.emplace_back(o, world.cameras()[c], views[c]);
  }

  std::atomic<bool> stop{false};
  auto fusion_run = std::async(std::launch::async, [&] { return fusion.Run(stop); });
  std::vector<std::future<EdgeRunSummary>> edge_runs;
  for (EdgeNode& edge : edges) edge_runs.push_back(std::async(std::launch::async, [&] { return edge.Run(stop); }));
  // Fusion ends by itself after the last frame or its idle timeout; this only guards the
  // bench against a hang in a node.
  const auto limit = std::chrono::duration<double>(args.start_delay_s + args.seconds + 60.0);
  fusion_run.wait_for(limit);
  // Once fusion is done every frame was published, so stopping the edges skips nothing.
  stop = true;
  Repeat repeat;
  std::exception_ptr failure;
  for (auto& run : edge_runs) {
    try {
      const EdgeRunSummary edge = run.get();
      repeat.edge_dropped += edge.dropped;
      repeat.edge_publish_p50_ms = std::max(repeat.edge_publish_p50_ms, edge.publish_p50_ms);
      repeat.edge_publish_max_ms = std::max(repeat.edge_publish_max_ms, edge.publish_max_ms);
    } catch (...) {
      failure = std::current_exception();
    }
  }
  repeat.fusion = fusion_run.get();  // rethrows fusion's own failure first
  if (failure) std::rethrow_exception(failure);
  return repeat;
}

/// The in-process pipeline: the same frames straight into FourDAssociator, timed per frame.
LatencySummary RunInProcess(const SyntheticWorld& world, const std::vector<SyntheticFrame>& frames, double fps) {
  AssociationOptions options;
  options.frame_rate_hz = fps;
  FourDAssociator associator(world.cameras(), world.layout(), options);
  LatencyWindow processing(frames.size());
  for (const SyntheticFrame& frame : frames) {
    const auto t0 = Clock::now();
    associator.Process(frame.detections);
    processing.Add(MillisecondsSince(t0));
  }
  return processing.Summary();
}

/// Median over repeats of one figure (nearest rank, as everywhere in tcap).
double Median(const std::vector<Repeat>& repeats, const std::function<double(const Repeat&)>& figure) {
  LatencyWindow across(repeats.size());
  for (const Repeat& r : repeats) across.Add(figure(r));
  return across.Summary().p50;
}

// ---- ddsperf ----------------------------------------------------------------------------

std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

/// Starts `program args...` with stdout and stderr to `log` and CYCLONEDDS_URI replaced by
/// `uri`, so ddsperf runs on the loopback config whatever this process's environment says.
pid_t Spawn(const std::string& program, const std::vector<std::string>& args, const std::string& uri,
            const std::string& log) {
  std::vector<std::string> env_strings{"CYCLONEDDS_URI=" + uri};
  for (char** e = environ; *e != nullptr; ++e)
    if (std::strncmp(*e, "CYCLONEDDS_URI=", 15) != 0) env_strings.emplace_back(*e);
  std::vector<char*> env, argv{const_cast<char*>(program.c_str())};
  for (std::string& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// Waits for `pid`, killing it after `timeout`: a wedged ddsperf cannot stall the bench.
void WaitBounded(pid_t pid, std::chrono::duration<double> timeout) {
  if (pid <= 0) return;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  int status = 0;
  while (Clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string DescribeDdsperf(const std::optional<DdsperfLatency>& l) {
  if (!l) return "no round trips measured (ddsperf printed no statistics)";
  return fmt::format("mean {:.1f}, p50 {:.1f}, p90 {:.1f}, p99 {:.1f}, max {:.1f} us ({} round trips, {} x 1 s)",
                     l->mean_us, l->p50_us, l->p90_us, l->p99_us, l->max_us, l->round_trips, l->intervals);
}

/// ddsperf's ping-pong on the same loopback config, between two processes (the UDP path of
/// a real local cluster) and within one process (the path this bench's nodes take).
void RunDdsperf(const BenchTransportArgs& args, int domain, std::ostream& out) {
  if (args.ddsperf_seconds <= 0) {
    out << "ddsperf: skipped (--ddsperf-seconds 0)\n";
    return;
  }
  const std::string ddsperf = FindOnPath("ddsperf");
  if (ddsperf.empty()) {
    out << "ddsperf: not found on PATH (Debian package cyclonedds-tools); no comparison\n";
    return;
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("tcap_bench_transport_{}", getpid());
  fs::create_directories(dir);
  const fs::path config = dir / "loopback.xml";
  std::ofstream(config) << dds::LoopbackConfigXml();
  const std::string uri = "file://" + config.string();
  const std::string id = std::to_string(domain), secs = fmt::format("{:g}", std::ceil(args.ddsperf_seconds));
  const auto bound = std::chrono::duration<double>(std::ceil(args.ddsperf_seconds) + 10.0);

  // The pong side outlives ping's -D so that ping's last interval has a partner throughout.
  const pid_t pong = Spawn(ddsperf, {"-i", id, "-D", fmt::format("{:g}", std::ceil(args.ddsperf_seconds) + 2), "pong"},
                           uri, (dir / "pong.log").string());
  const pid_t ping = Spawn(ddsperf, {"-i", id, "-D", secs, "ping"}, uri, (dir / "ping.log").string());
  WaitBounded(ping, bound);
  if (pong > 0) kill(pong, SIGTERM);
  WaitBounded(pong, std::chrono::seconds(3));
  const auto two = ParseDdsperfPing(Slurp(dir / "ping.log"));

  const pid_t local = Spawn(ddsperf, {"-L", "-i", id, "-D", secs, "ping", "pong"}, uri, (dir / "local.log").string());
  WaitBounded(local, bound);
  const auto one = ParseDdsperfPing(Slurp(dir / "local.log"));
  std::error_code ignored;
  fs::remove_all(dir, ignored);

  out << fmt::format("ddsperf ({}), ping-pong round trip of its minimal sample, loopback config, {} s, domain {}:\n",
                     ddsperf, secs, domain);
  out << fmt::format("  {:<38}{}\n", "two processes (loopback UDP):", DescribeDdsperf(two));
  out << fmt::format("  {:<38}{}\n", "one process (-L, as the nodes here):", DescribeDdsperf(one));
  out << "  (one-way latency is about half a round trip)\n";
}

// ---- the bench ---------------------------------------------------------------------------

/// Whether the arguments describe a run (frame_count: the frames of one run).
bool TransportArgsValid(const BenchTransportArgs& args, int frame_count) {
  return args.fps > 0 && args.seconds > 0 && frame_count >= 1 && args.repeats >= 1 && args.domain >= -1 &&
         args.domain <= 231 && !(args.ddsperf_seconds < 0) && !(args.start_delay_s < 0);
}

/// The synthetic rig and people of the bench, or nullopt (reported to `err`) for invalid options.
std::optional<SyntheticWorld> MakeTransportWorld(const BenchTransportArgs& args, int frame_count, std::ostream& err) {
  std::optional<SyntheticWorld> world;
  try {
    SyntheticWorldOptions options;
    options.camera_count = args.cameras;
    options.person_count = args.people;
    options.fps = args.fps;
    options.frame_count = frame_count;
    world.emplace(options);
  } catch (const std::invalid_argument& e) {
    err << "tcap bench transport: " << e.what() << "\n";
  }
  return world;
}

/// Every camera's detections over the frames: what its edge publishes.
std::vector<std::vector<ViewDetections>> ViewsByCamera(const std::vector<SyntheticFrame>& frames, int cameras) {
  std::vector<std::vector<ViewDetections>> views(cameras);
  for (const SyntheticFrame& frame : frames)
    for (int c = 0; c < cameras; ++c) views[c].push_back(frame.detections[c]);
  return views;
}

/// Every repeat: the DDS run, then the in-process baseline; false (reported to `err`) when one fails.
bool RunRepeats(const SyntheticWorld& world, const std::vector<SyntheticFrame>& frames,
                const std::vector<std::vector<ViewDetections>>& views, const BenchTransportArgs& args, int domain,
                std::vector<Repeat>* repeats, std::ostream& err) {
  for (int r = 0; r < args.repeats; ++r) {
    try {
      Repeat repeat = RunOverDds(world, views, args, domain);
      // The baseline runs alone on the machine, after the DDS run, on the same frames.
      repeat.in_process = RunInProcess(world, frames, args.fps);
      repeat.added_p50_ms = repeat.fusion.end_to_end_p50_ms - repeat.in_process.p50;
      repeat.added_p99_ms = repeat.fusion.end_to_end_p99_ms - repeat.in_process.p99;
      repeats->push_back(std::move(repeat));
    } catch (const std::exception& e) {
      err << "tcap bench transport: repeat " << r + 1 << ": " << e.what() << "\n";
      return false;
    }
  }
  return true;
}

using Figure = std::function<double(const Repeat&)>;

/// The result table: a row per figure, with a column per repeat and their median.
struct RepeatTable {
  const std::vector<Repeat>& repeats;
  std::ostream& out;

  /// The column titles.
  void Header() const {
    std::string header = fmt::format("{:<36}", "");
    for (size_t r = 1; r <= repeats.size(); ++r) header += fmt::format("{:>10}", fmt::format("repeat {}", r));
    out << header << fmt::format("{:>10}\n", "median");
  }

  /// One figure's row; `median` replaces the median of the repeats when given.
  void Row(const std::string& label, const Figure& figure, int decimals, std::optional<double> median = {}) const {
    std::string line = fmt::format("{:<36}", label);
    for (const Repeat& r : repeats) line += fmt::format("{:>10.{}f}", figure(r), decimals);
    out << line << fmt::format("{:>10.{}f}\n", median ? *median : Median(repeats, figure), decimals);
  }
};

/// The latency rows (ms); returns the added latency's p50 and p99 over the repeats.
std::pair<double, double> PrintLatencyRows(const RepeatTable& table) {
  const Figure e2e_p50 = [](const Repeat& r) { return r.fusion.end_to_end_p50_ms; };
  const Figure e2e_p99 = [](const Repeat& r) { return r.fusion.end_to_end_p99_ms; };
  const Figure local_p50 = [](const Repeat& r) { return r.in_process.p50; };
  const Figure local_p99 = [](const Repeat& r) { return r.in_process.p99; };
  table.Row("DDS capture->published p50 (ms)", e2e_p50, 3);
  table.Row("DDS capture->published p90 (ms)", [](const Repeat& r) { return r.fusion.end_to_end_p90_ms; }, 3);
  table.Row("DDS capture->published p99 (ms)", e2e_p99, 3);
  table.Row("DDS capture->published max (ms)", [](const Repeat& r) { return r.fusion.end_to_end_max_ms; }, 3);
  table.Row("in-process processing p50 (ms)", local_p50, 3);
  table.Row("in-process processing p99 (ms)", local_p99, 3);
  // A difference can be negative, which LatencyWindow would drop: the median column of
  // the added latency is the difference of the medians instead.
  const double added_p50 = Median(table.repeats, e2e_p50) - Median(table.repeats, local_p50);
  const double added_p99 = Median(table.repeats, e2e_p99) - Median(table.repeats, local_p99);
  table.Row("added latency p50 (ms)", [](const Repeat& r) { return r.added_p50_ms; }, 3, added_p50);
  table.Row("added latency p99 (ms)", [](const Repeat& r) { return r.added_p99_ms; }, 3, added_p99);
  table.Row("edge publish p50, slowest (ms)", [](const Repeat& r) { return r.edge_publish_p50_ms; }, 3);
  table.Row("edge publish max (ms)", [](const Repeat& r) { return r.edge_publish_max_ms; }, 3);
  table.Row("fusion processing p50 (ms)", [](const Repeat& r) { return r.fusion.processing_p50_ms; }, 3);
  table.Row("fusion processing p99 (ms)", [](const Repeat& r) { return r.fusion.processing_p99_ms; }, 3);
  table.Row("fusion processing max (ms)", [](const Repeat& r) { return r.fusion.processing_max_ms; }, 3);
  return {added_p50, added_p99};
}

/// The rows that count frames and samples.
void PrintCountRows(const RepeatTable& table, int frame_count) {
  table.Row(fmt::format("frames produced (of {})", frame_count), [](const Repeat& r) { return double(r.fusion.frames); }, 0);
  table.Row("incomplete frames",
            [](const Repeat& r) { return double(r.fusion.frames - r.fusion.complete_frames); }, 0);
  table.Row("max pending frames in fusion", [](const Repeat& r) { return double(r.fusion.max_pending_frames); }, 0);
  table.Row("edge samples dropped", [](const Repeat& r) { return double(r.edge_dropped); }, 0);
}

/// Whether the added latency and fusion's backlog met the targets.
void PrintTargets(const std::vector<Repeat>& repeats, int frame_count, double added_p50, double added_p99,
                  std::ostream& out) {
  const bool keeping_up = std::all_of(repeats.begin(), repeats.end(), [&](const Repeat& r) {
    return r.fusion.frames == frame_count && r.fusion.max_pending_frames <= kKeepingUpPending;
  });
  out << fmt::format("target: added p50 < {:g} ms {} ({:.3f}), added p99 < {:g} ms {} ({:.3f}), fusion keeping up "
                     "(every frame, <= {} pending) {}\n",
                     kTargetP50Ms, added_p50 < kTargetP50Ms ? "met" : "MISSED", added_p50, kTargetP99Ms,
                     added_p99 < kTargetP99Ms ? "met" : "MISSED", added_p99, kKeepingUpPending,
                     keeping_up ? "yes" : "NO");
}

}  // namespace

std::optional<DdsperfLatency> ParseDdsperfPing(std::string_view output) {
  static const std::regex line(
      R"(size \d+ mean ([0-9.]+)us min [0-9.]+us 50% ([0-9.]+)us 90% ([0-9.]+)us 99% ([0-9.]+)us max ([0-9.]+)us cnt (\d+))");
  struct Interval {
    double mean, p50, p90, p99, max;
    long long count;
  };
  std::vector<Interval> intervals;
  const std::string text(output);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    intervals.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]),
                         std::stoll(m[6])});
  }
  if (intervals.empty()) return std::nullopt;
  if (intervals.size() > 1) intervals.erase(intervals.begin());
  DdsperfLatency result;
  result.intervals = static_cast<int>(intervals.size());
  LatencyWindow p50(intervals.size()), p90(intervals.size()), p99(intervals.size());
  double weighted = 0;
  for (const Interval& i : intervals) {
    p50.Add(i.p50);
    p90.Add(i.p90);
    p99.Add(i.p99);
    result.max_us = std::max(result.max_us, i.max);
    result.round_trips += i.count;
    weighted += i.mean * static_cast<double>(i.count);
  }
  result.mean_us = result.round_trips > 0 ? weighted / static_cast<double>(result.round_trips) : 0;
  result.p50_us = p50.Summary().p50;
  result.p90_us = p90.Summary().p50;
  result.p99_us = p99.Summary().p50;
  return result;
}

int RunBenchTransport(const BenchTransportArgs& args, std::ostream& out, std::ostream& err) {
  const int frame_count = static_cast<int>(std::lround(args.fps * args.seconds));
  if (!TransportArgsValid(args, frame_count)) {
    err << "tcap bench transport: need --fps > 0, --seconds > 0 (at least one frame), --repeats >= 1, "
           "--domain -1 or 0..231, --ddsperf-seconds >= 0\n";
    return 2;
  }
  const int domain = args.domain >= 0 ? args.domain : 100 + static_cast<int>(getpid() % 100);
  const std::optional<SyntheticWorld> world = MakeTransportWorld(args, frame_count, err);
  if (!world) return 2;
  // Frames are generated up front: the edges only publish, as a camera's detector would.
  const std::vector<SyntheticFrame> frames = world->Generate();
  std::vector<Repeat> repeats;
  if (!RunRepeats(*world, frames, ViewsByCamera(frames, args.cameras), args, domain, &repeats, err)) return 1;

  out << fmt::format("bench transport: {} cameras x {:g} fps, {} people, {} frames ({:g} s) per run, {} repeats, "
                     "DDS domain {}\n",
                     args.cameras, args.fps, args.people, frame_count, args.seconds, args.repeats, domain);
  out << "DDS path: fusion + one edge per camera, threads of this process, loopback config (Cyclone delivers "
         "between them inside the process); in-process: FourDAssociator alone\n";
  const RepeatTable table{repeats, out};
  table.Header();
  const auto [added_p50, added_p99] = PrintLatencyRows(table);
  PrintCountRows(table, frame_count);
  PrintTargets(repeats, frame_count, added_p50, added_p99, out);
  RunDdsperf(args, domain, out);
  return 0;
}

void AddBenchTransportCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchTransportArgs>();
  CLI::App* cmd =
      bench.add_subcommand("transport", "Latency the DDS path adds to the pipeline (synthetic rig, loopback), vs ddsperf");
  cmd->add_option("--cameras", args->cameras, "Cameras, one edge node each")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--people", args->people, "People in the synthetic world")->check(CLI::Range(1, 10))->capture_default_str();
  cmd->add_option("--fps", args->fps, "Frame rate of every edge (Hz)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seconds", args->seconds, "Length of each run (s)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "Independent runs")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--domain", args->domain, "DDS domain id (-1: derived from the process id)")
      ->check(CLI::Range(-1, 231))->capture_default_str();
  cmd->add_option("--ddsperf-seconds", args->ddsperf_seconds,
                  "Length of each ddsperf ping-pong (s, 0: skip; statistics start after 2 s)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([action, args] { *action = [args] { return RunBenchTransport(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap
