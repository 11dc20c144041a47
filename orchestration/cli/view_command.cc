#include "orchestration/cli/view_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/body_model/builtin_model.h"
#include "common/io/calibration_io.h"
#include "common/io/http_access.h"
#include "common/io/io_error.h"
#include "fusion/export/run_outputs.h"
#include "fusion/viewer/viewer_frame.h"
#include "orchestration/process/run_manifest.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A run's outputs by frame, ready to answer the page's requests.
struct RunFrames {
  int first_frame = 0;
  std::vector<std::vector<Skeleton3D>> skeletons;  ///< [frame - first_frame]
  std::vector<std::vector<FittedPerson>> fits;
  std::vector<viewer::ViewerNode> nodes;
};

RunFrames ReadRunFrames(const std::string& run_dir) {
  const std::map<int, exporter::PersonTrack> tracks = exporter::ReadPersonTracks(run_dir);
  RunFrames run;
  int first = -1, last = -1;
  for (const auto& [id, track] : tracks) {
    first = first < 0 ? track.first_frame : std::min(first, track.first_frame);
    last = std::max(last, track.last_frame());
  }
  if (first < 0) throw IoError(run_dir + ": the run has no people (keypoints3d/ and smpl/ are empty)");
  run.first_frame = first;
  run.skeletons.resize(last - first + 1);
  run.fits.resize(last - first + 1);
  for (const auto& [id, track] : tracks)
    for (size_t f = 0; f < track.frames.size(); ++f) {
      const size_t index = track.first_frame + f - first;
      if (track.frames[f].skeleton) run.skeletons[index].push_back(*track.frames[f].skeleton);
      if (track.frames[f].fit) run.fits[index].push_back(*track.frames[f].fit);
    }
  return run;
}

/// The summary's number `field` (summaries are flat: SummaryJson), or -1.
double Figure(const json& summary, const char* field) {
  return summary.contains(field) && summary.at(field).is_number() ? summary.at(field).get<double>() : -1;
}

/// Per node figures of RUN/summary.json: `tcap process` (one process: the cameras'
/// detection time, association time, the run's rate) or `tcap cluster` (the fusion node's
/// end-to-end latency). None without a summary (a `tcap replay` run).
std::vector<viewer::ViewerNode> RunNodes(const std::string& run_dir) {
  std::ifstream in(fs::path(run_dir) / "summary.json");
  if (!in) return {};
  const json summary = json::parse(in, nullptr, false);
  if (!summary.is_object()) return {};
  if (summary.contains("fusion") && summary["fusion"].is_object())
    return {{"fusion", Figure(summary["fusion"], "end_to_end_p50_ms"), -1}};
  std::vector<viewer::ViewerNode> nodes;
  const double fps = Figure(summary, "frames_per_second");
  for (const json& c : summary.value("cameras", json::array()))
    if (c.is_object()) nodes.push_back({c.value("name", "camera"), Figure(c, "detect_p50_ms"), fps});
  nodes.push_back({"fusion", Figure(summary, "association_p50_ms"), fps});
  return nodes;
}

/// The calibration file: --calibration, else the run manifest's.
std::string CalibrationPath(const ViewArgs& args, double* fps) {
  const std::string manifest = RunManifestPath(args.run_dir);
  if (fs::exists(manifest)) {
    const RunManifest m = ReadRunManifest(manifest);
    *fps = m.fps;
    if (args.calibration.empty()) return m.calibration;
  }
  if (!args.calibration.empty()) return args.calibration;
  throw IoError(manifest +
                " is missing (a tcap replay run has none): give the rig's calibration with --calibration CAL");
}

/// The page's request {"get": frame} answered with that frame ("" for anything else).
std::string AnswerRequest(const RunFrames& run, const std::string& message) {
  const json request = json::parse(message, nullptr, false);
  if (!request.is_object() || !request.contains("get") || !request["get"].is_number_integer()) return "";
  const int frame = request["get"].get<int>();
  const int index = frame - run.first_frame;
  if (index < 0 || index >= static_cast<int>(run.skeletons.size())) return "";
  return viewer::FrameJson(frame, viewer::ViewerPeople(run.skeletons[index], run.fits[index], BuiltinBodyModel()),
                           run.nodes);
}

}  // namespace

std::unique_ptr<viewer::ViewerServer> OpenRunViewer(const ViewArgs& args) {
  viewer::ViewerServerOptions options;
  options.address = args.address;
  if (!args.token_file.empty()) options.token = ReadTokenFile(args.token_file);
  options.three_dir = args.three_dir;
  options.Validate();
  auto run = std::make_shared<RunFrames>(ReadRunFrames(args.run_dir));
  run->nodes = RunNodes(args.run_dir);
  double fps = 0;
  std::vector<viewer::ViewerCamera> cameras;
  for (const Camera& camera : LoadCalibration(CalibrationPath(args, &fps)))
    cameras.push_back(viewer::CameraFrustum(camera));
  if (args.fps > 0) fps = args.fps;
  const std::string scene = viewer::SceneJson(cameras, BuiltinBodyModel().data().faces, run->first_frame,
                                              static_cast<int>(run->skeletons.size()), fps > 0 ? fps : 25.0);
  return std::make_unique<viewer::ViewerServer>(options, scene,
                                                [run](const std::string& m) { return AnswerRequest(*run, m); });
}

int RunView(const ViewArgs& args, const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  std::unique_ptr<viewer::ViewerServer> server;
  try {
    server = OpenRunViewer(args);
  } catch (const std::exception& e) {
    err << "tcap view: " << e.what() << "\n";
    return 2;
  }
  out << "tcap view: serving " << args.run_dir << " at " << server->url() << " (Ctrl-C stops)" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  while (!stop) {
    if (args.seconds > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(args.seconds))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

namespace {
std::atomic<bool> g_view_stop{false};
void OnViewStop(int) { g_view_stop = true; }
}  // namespace

void AddViewCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "A finished run in the 3D web viewer (a browser page)");
  cmd->add_option("run", args->run_dir, "Run folder of tcap process, replay or cluster")->required();
  cmd->add_option("--address", args->address, "HOST:PORT to serve on (port 0: a free one)")->capture_default_str();
  cmd->add_option("--three", args->three_dir, "npm folder of three.js (scripts/fetch_models.sh fills build/npm)")
      ->capture_default_str();
  cmd->add_option("--token-file", args->token_file,
                  "A file holding the token the browser gives once as ?token=... (required off loopback)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--calibration", args->calibration, "Calibration file (default: RUN/inputs.json's)");
  cmd->add_option("--fps", args->fps, "Playback rate (default: the run's, else 25)");
  cmd->add_option("--seconds", args->seconds, "Stop after this many seconds (default: until Ctrl-C)");
  cmd->callback([args, action] {
    *action = [args] {
      std::signal(SIGINT, OnViewStop);
      std::signal(SIGTERM, OnViewStop);
      return RunView(*args, g_view_stop, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap
