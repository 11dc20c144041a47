#include "orchestration/cluster/cluster_run.h"
#include "orchestration/nodes/option_checks.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <regex>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "orchestration/nodes/dds_args.h"
#include "orchestration/cluster/cluster_losses.h"
#include "orchestration/cluster/monitor.h"
#include "orchestration/nodes/node_commands.h"
#include "orchestration/cluster/recorded_rig.h"
#include "orchestration/cluster/cluster_render.h"

namespace tcap {
namespace {

std::string BinDir(const ClusterRunArgs& args) {
  if (!args.bin_dir.empty()) return args.bin_dir;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("build/bin") : self.parent_path().string();
}

/// The flags every node shares: the DDS domain and profile, and the rig.
std::vector<std::string> CommonFlags(const ClusterConfig& c, long long frames) {
  std::vector<std::string> flags = {"--fps", fmt::format("{}", c.fps), "--domain", std::to_string(c.dds_domain),
                                    "--dds-config", c.dds_config};
  if (!c.dds_peers.empty()) {
    std::string peers;
    for (const auto& p : c.dds_peers) peers += (peers.empty() ? "" : ",") + p;
    flags.insert(flags.end(), {"--peers", peers});
  }
  if (c.synthetic_total) {
    // The scenario's own camera count unless the config overrides it (--synthetic-cameras
    // is then the total world's camera override).
    flags.insert(flags.end(), {"--synthetic-total", c.synthetic_total_rig.scenario, "--synthetic-seed",
                               std::to_string(c.synthetic_total_rig.seed), "--synthetic-frames",
                               std::to_string(frames > 0 ? frames : 250)});
    if (c.synthetic_total_rig.cameras_given)
      flags.insert(flags.end(), {"--synthetic-cameras", std::to_string(c.synthetic_total_rig.cameras)});
  } else if (c.synthetic) {
    flags.insert(flags.end(), {"--synthetic-cameras", std::to_string(c.synthetic_rig.cameras), "--synthetic-people",
                               std::to_string(c.synthetic_rig.people), "--synthetic-seed",
                               std::to_string(c.synthetic_rig.seed), "--synthetic-frames",
                               std::to_string(frames > 0 ? frames : 250)});
  } else {
    flags.insert(flags.end(), {"--calibration", c.calibration});
  }
  return flags;
}

/// `--security DIR/<node>` for a secured rig, nothing otherwise.
std::vector<std::string> SecurityFlags(const ClusterConfig& c, const std::string& node) {
  if (c.security.empty()) return {};
  return {"--security", NodeSecurity(c, node)};
}

/// A config that spreads the nodes over several hosts, run here: loopback carries the traffic.
void RunLocally(ClusterConfig* config, std::ostream& out) {
  bool remote_hosts = config->fusion_host != "localhost";
  for (const CameraNodeConfig& cam : config->cameras) remote_hosts |= cam.host != "localhost";
  if (remote_hosts && config->dds_config == "lan-unicast") {
    // The config places nodes on several machines; this run puts them all here, where the
    // LAN peers may not even resolve: loopback carries the same traffic.
    out << "tcap cluster: note: the config spreads the nodes over several hosts; this local run starts "
           "every node on this machine and uses the loopback DDS profile\n";
    config->dds_config = "loopback";
    config->dds_peers.clear();
  }
}

/// Polls the nodes until fusion finishes or `stop`; on a terminal, redraws the live
/// per-node table every second (the same health reports `tcap monitor` shows).
void Supervise(const ClusterConfig& config, Supervisor& supervisor, const std::atomic<bool>& stop, std::ostream& out) {
  const bool live_table = isatty(STDOUT_FILENO) != 0;
  std::optional<dds::Participant> participant;
  std::optional<dds::Topic<tcap_NodeHealth>> health_topic;
  std::optional<dds::Reader<tcap_NodeHealth>> health_reader;
  if (live_table) {
    participant.emplace(ParticipantFrom(DdsArgs{config.dds_domain, config.dds_config, "", NodeSecurity(config, "monitor")}));
    health_topic.emplace(*participant);
    health_reader.emplace(*participant, *health_topic);
  }
  HealthTable table;
  auto next_draw = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (!stop && !supervisor.processes()[0].finished) {
    supervisor.Poll();
    if (live_table) {
      health_reader->Take([&](const tcap_NodeHealth& sample, const dds_sample_info_t&) {
        table.Update(dds::FromWire(sample), std::chrono::steady_clock::now());
      });
      if (std::chrono::steady_clock::now() >= next_draw) {
        out << "\033[H\033[2J" << fmt::format("tcap cluster '{}'\n", config.name)
            << table.Render(std::chrono::steady_clock::now()) << std::flush;
        next_draw += std::chrono::seconds(1);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

/// summary.json: the fusion node's own summary plus each node's restarts and exit, and
/// where the run's frames were lost ("frames", see cluster_losses.h).
nlohmann::json WriteClusterSummary(const ClusterConfig& config, const Supervisor& supervisor,
                                   const std::string& out_dir, long long frames) {
  nlohmann::json summary;
  summary["cluster"] = config.name;
  if (std::ifstream in(std::filesystem::path(out_dir) / "fusion_summary.json"); in) summary["fusion"] = nlohmann::json::parse(in, nullptr, false);
  for (const ProcessState& p : supervisor.processes()) {
    nlohmann::json node = {{"name", p.spec.name}, {"restarts", p.restarts}, {"exit_code", p.last_exit_code}};
    if (std::ifstream in(std::filesystem::path(out_dir) / (p.spec.name + "_summary.json")); in)
      node["summary"] = nlohmann::json::parse(in, nullptr, false);
    summary["nodes"].push_back(node);
  }
  const int64_t written = CountWrittenFrames((std::filesystem::path(out_dir) / "keypoints3d").string(), frames);
  summary["frames"] = LossesJson(CountClusterLosses(summary, frames, written));
  std::ofstream(std::filesystem::path(out_dir) / "summary.json") << summary.dump(2) << "\n";
  return summary;
}

/// The nodes' exits, fusion's per-camera delivery and what the parts and the fit produced.
void PrintClusterSummary(const ClusterConfig& config, const Supervisor& supervisor, const nlohmann::json& summary,
                         std::ostream& out) {
  out << fmt::format("{:<12} {:>9} {:>10}\n", "node", "restarts", "exit code");
  for (const ProcessState& p : supervisor.processes())
    out << fmt::format("{:<12} {:>9} {:>10}\n", p.spec.name, p.restarts, p.last_exit_code);
  if (summary.contains("fusion") && summary["fusion"].is_object()) {
    const auto& f = summary["fusion"];
    out << fmt::format("frames {} ({} complete); capture-to-skeletons p50 {:.2f} ms p99 {:.2f} ms\n",
                       f.value("frames", 0), f.value("complete_frames", 0), f.value("end_to_end_p50_ms", 0.0),
                       f.value("end_to_end_p99_ms", 0.0));
    out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>6}\n", "camera", "received", "late", "missing", "lost");
    for (const auto& cam : f.value("cameras", nlohmann::json::array()))
      out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>6}\n", cam.value("name", std::string("?")), cam.value("received", 0),
                         cam.value("late", 0), cam.value("missing", 0), cam.value("lost", 0));
  }
  if (config.fit || config.parts != "off") {  // what the part bootstrapping and the fit produced
    long long parts = 0;
    for (const auto& n : summary["nodes"])
      if (n.contains("summary") && n["summary"].is_object()) parts += n["summary"].value("parts_published", 0LL);
    const nlohmann::json f = summary.value("fusion", nlohmann::json::object());
    out << fmt::format("parts {}: {} published by the edges, {} received by fusion; fit: {} smpl frames\n",
                       config.parts, parts, f.is_object() ? f.value("parts_received", 0LL) : 0LL,
                       f.is_object() ? f.value("smpl_frames", 0LL) : 0LL);
  }
}

}  // namespace

std::string NodeSecurity(const ClusterConfig& config, const std::string& node) {
  return config.security.empty() ? std::string() : (std::filesystem::path(config.security) / node).string();
}

std::vector<ProcessSpec> ClusterProcesses(const ClusterConfig& c, const ClusterRunArgs& args, long long start_wall_ns) {
  const std::filesystem::path out(args.out), logs = out / "logs";
  const std::string bin = BinDir(args);
  const long long frames = args.frames > 0 ? args.frames : c.frames;
  std::vector<ProcessSpec> specs;

  ProcessSpec fusion{"fusion", {bin + (c.SyntheticWorld() ? "/tcap-fusion-sim" : "/tcap-fusion"), "--out", out.string(), "--record", (out / "run.tcaprec").string(),
                                "--summary", (out / "fusion_summary.json").string(), "--deadline-ms",
                                fmt::format("{}", c.deadline_ms)},
                     (logs / "fusion.log").string(), true, {}};
  if (frames > 0) fusion.argv.insert(fusion.argv.end(), {"--frames", std::to_string(frames)});
  for (auto& f : SecurityFlags(c, fusion.name)) fusion.argv.push_back(f);
  if (!c.metrics.empty()) fusion.argv.insert(fusion.argv.end(), {"--metrics", c.metrics});
  if (!c.metrics.empty() && !c.metrics_token_file.empty())
    fusion.argv.insert(fusion.argv.end(), {"--metrics-token-file", c.metrics_token_file});
  if (!c.viewer.empty() && !c.viewer_token_file.empty())
    fusion.argv.insert(fusion.argv.end(), {"--viewer-token-file", c.viewer_token_file});
  if (c.fit) fusion.argv.push_back("--fit");
  if (!c.vmc.empty()) fusion.argv.insert(fusion.argv.end(), {"--vmc", c.vmc});
  if (!c.viewer.empty()) fusion.argv.insert(fusion.argv.end(), {"--viewer", c.viewer});
  if (c.FromFrames()) fusion.argv.insert(fusion.argv.end(), {"--layout", c.FrameLayout(), "--recorded"});
  if (c.FromFrames() && c.fit && c.parts != "off") fusion.argv.push_back("--expect-parts");
  fusion.final_exit_codes = {kExitNoPeople};
  for (auto& f : CommonFlags(c, frames)) fusion.argv.push_back(f);
  specs.push_back(std::move(fusion));

  for (const CameraNodeConfig& cam : c.cameras) {
    ProcessSpec edge{"edge-" + cam.id,
                     {bin + (c.SyntheticWorld() ? "/tcap-edge-sim" : "/tcap-edge"), "--camera", cam.id, "--start-at-ns", std::to_string(start_wall_ns),
                      "--summary", (out / ("edge-" + cam.id + "_summary.json")).string()},
                     (logs / ("edge-" + cam.id + ".log")).string(), true, {}};
    if (frames > 0) edge.argv.insert(edge.argv.end(), {"--last-frame", std::to_string(frames - 1)});
    for (auto& f : SecurityFlags(c, edge.name)) edge.argv.push_back(f);
    if (cam.source.kind == CameraSourceConfig::Kind::kReplay)
      edge.argv.insert(edge.argv.end(), {"--detections", cam.source.detections});
    if (cam.source.FromFrames()) {
      const bool video = cam.source.kind == CameraSourceConfig::Kind::kVideo;
      edge.argv.insert(edge.argv.end(), {video ? "--video" : "--images", cam.source.frames, "--body-model",
                                         c.detectors.body, "--body-layout", c.FrameLayout()});
      if (!c.detectors.models.empty()) edge.argv.insert(edge.argv.end(), {"--models", c.detectors.models});
      edge.argv.push_back("--paced");  // recorded: advance on fusion's acknowledgements
      if (cam.source.offset > 0) edge.argv.insert(edge.argv.end(), {"--offset", std::to_string(cam.source.offset)});
      if (c.parts != "off") {
        edge.argv.insert(edge.argv.end(), {"--hand-model", c.detectors.hand, "--palm-model", c.detectors.palm_model,
                                           "--search-interval", std::to_string(c.detectors.search_interval)});
        if (!c.detectors.palm) edge.argv.push_back("--no-palm");
        if (!c.detectors.track) edge.argv.push_back("--no-track");
      }
    }
    if (c.parts != "off")
      edge.argv.insert(edge.argv.end(),
                       {"--parts", c.parts, "--skeleton-deadline-ms", fmt::format("{}", c.skeleton_deadline_ms)});
    for (auto& f : CommonFlags(c, frames)) edge.argv.push_back(f);
    specs.push_back(std::move(edge));
  }
  return specs;
}

namespace {

/// A run into the folder of an earlier one replaces its recordings (run.tcaprec, and the
/// run.N.tcaprec of fusion restarts: a restarted fusion never truncates its predecessor's).
void RemoveEarlierRecordings(const std::filesystem::path& folder, std::ostream& out) {
  static const std::regex kRecording(R"(run(\.[0-9]+)?\.tcaprec(\.index-part)?)");
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!std::regex_match(entry.path().filename().string(), kRecording)) continue;
    out << "tcap cluster: replacing " << entry.path().string() << " of an earlier run\n";
    std::filesystem::remove(entry.path());
  }
}

}  // namespace

int RunCluster(const ClusterRunArgs& args, std::ostream& out, std::ostream& err) {
  ClusterConfig config;
  try {
    config = LoadClusterConfig(args.config);
  } catch (const std::exception& e) {
    err << "tcap cluster: " << e.what() << "\n";
    return 2;
  }
  std::filesystem::create_directories(std::filesystem::path(args.out) / "logs");
  RemoveEarlierRecordings(args.out, out);
  RunLocally(&config, out);

  // Edges start their frame clocks together, a few seconds out, once everyone is up (an
  // edge loads OpenCV's video stack, ~0.7 s of dynamic linking, and its networks first).
  const long long start_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 (std::chrono::system_clock::now() + std::chrono::seconds(6)).time_since_epoch())
                                 .count();
  Supervisor supervisor;
  const std::atomic<bool>& stop = StopOnSignals();
  ClusterRunArgs run = args;
  try {
    if (config.FromFrames()) run.frames = PrepareRecordedRig(config, args.out, args.frames > 0 ? args.frames : config.frames, out);
    for (ProcessSpec& spec : ClusterProcesses(config, run, start_ns)) supervisor.Start(std::move(spec));
  } catch (const std::exception& e) {
    err << "tcap cluster: " << e.what() << "\n";
    return 2;
  }
  out << fmt::format("tcap cluster '{}': fusion + {} edges started, logs in {}/logs\n", config.name,
                     config.cameras.size(), args.out);
  Supervise(config, supervisor, stop, out);
  supervisor.StopAll();

  const long long frames = run.frames > 0 ? run.frames : config.frames;
  const nlohmann::json summary = WriteClusterSummary(config, supervisor, args.out, frames);
  PrintClusterSummary(config, supervisor, summary, out);
  const ClusterLosses losses = CountClusterLosses(summary, frames, summary["frames"].value("written", int64_t{0}));
  PrintClusterLosses(losses, out);
  out << "summary: " << (std::filesystem::path(args.out) / "summary.json").string() << "\n";
  const int fusion_exit = supervisor.processes()[0].last_exit_code;
  if (fusion_exit == kExitNoPeople)
    err << "tcap cluster: error: fusion produced no person in any frame (see " << args.out << "/logs/fusion.log)\n";
  if (stop) return 130;
  if (fusion_exit != 0) return 1;
  if (!losses.ok()) {
    // A run that finished but dropped frames because the machine could not keep up is
    // not a success: its output has holes the frame rate promised not to have.
    err << "tcap cluster: error: " << losses.overload_lost << " frames lost to overload (see \"frames\" in "
        << args.out << "/summary.json)\n";
    return kExitFramesLost;
  }
  return 0;
}

namespace {

/// Which deployment files `tcap cluster render` prints.
struct DeploymentFormat {
  bool compose = false, kubernetes = false;
};

int RunRender(const ClusterRunArgs& args, const DeploymentFormat& format) {
  if (!format.compose && !format.kubernetes) {
    std::cerr << "tcap cluster render: choose --compose or --kubernetes\n";
    return 2;
  }
  try {
    const ClusterConfig config = LoadClusterConfig(args.config);
    std::cout << (format.compose ? RenderCompose(config) : RenderKubernetes(config));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tcap cluster render: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void AddClusterCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ClusterRunArgs>();
  CLI::App* cmd = app.add_subcommand("cluster", "Run a whole rig on this machine from its cluster config");
  cmd->add_option("--config", args->config, "Cluster YAML (see orchestration/configs/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output folder: keypoints3d/, logs/, run.tcaprec, summary.json");
  cmd->add_option("--frames", args->frames, "Frames to run (overrides the config)");
  auto render = std::make_shared<DeploymentFormat>();
  CLI::App* render_cmd = cmd->add_subcommand("render", "Print the deployment files for the config's rig");
  auto* compose = render_cmd->add_flag("--compose", render->compose, "docker compose file");
  render_cmd->add_flag("--kubernetes", render->kubernetes, "Kubernetes manifests")->excludes(compose);
  // `render` uses --config too; --out is then not needed. The subcommand's callback runs
  // before its parent's, so the parent keeps an action that is already set.
  render_cmd->callback([action, args, render] { *action = [args, render] { return RunRender(*args, *render); }; });
  cmd->callback([action, args] {
    if (*action) return;
    *action = [args] {
      if (args->out.empty()) {
        std::cerr << "tcap cluster: --out is required\n";
        return 2;
      }
      PrepareOutputFolder(args->out, "--out");
      return RunCluster(*args, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap
