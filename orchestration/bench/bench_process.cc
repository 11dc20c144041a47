#include "orchestration/bench/bench_process.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fusion/quality/sample_statistics.h"
#include "orchestration/process/process_command.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

struct BenchProcessArgs {
  ProcessArgs process;  ///< calibration, inputs, frames, threads, detectors
  int repeats = 3;
};

/// One profile's figures over the repeats: frames/s and, per view, ms of detection and of
/// the part stage (medians over cameras of each run's p50, then over runs).
struct ProfileFigures {
  std::vector<double> fps, detect_ms, parts_ms;
};

bool RunProfile(const BenchProcessArgs& args, const std::string& parts, bool fit, ProfileFigures* figures) {
  for (int r = 0; r < args.repeats; ++r) {
    ProcessArgs run = args.process;
    run.parts = parts;
    run.fit = fit;
    run.report = run.render = false;
    run.out = (fs::temp_directory_path() / fmt::format("tcap_bench_process_{}_{}", ::getpid(), r)).string();
    std::ostringstream log, warnings;  // shown when the run fails; the rules said once a run are noise here
    const int code = RunProcess(run, log, warnings);
    if (code != 0) {
      std::cerr << log.str() << warnings.str();
      return false;
    }
    std::ifstream in(fs::path(run.out) / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    figures->fps.push_back(summary.at("frames_per_second").get<double>());
    std::vector<double> detect, part;
    for (const auto& camera : summary.at("cameras")) {
      detect.push_back(camera.at("detect_p50_ms").get<double>());
      part.push_back(camera.at("bootstrap_p50_ms").get<double>());
    }
    figures->detect_ms.push_back(Median(detect));
    figures->parts_ms.push_back(Median(part));
    fs::remove_all(run.out);
  }
  return true;
}

int RunBenchProcess(const BenchProcessArgs& args) {
  std::cout << fmt::format("tcap bench process: {} frames, {} runs per profile (medians), {} cameras at once\n",
                           args.process.frames, args.repeats,
                           args.process.threads > 0 ? std::to_string(args.process.threads) : "one per core");
  std::cout << fmt::format("{:<34} {:>10} {:>18} {:>17}\n", "profile", "frames/s", "detect ms / view",
                           "parts ms / view");
  const std::vector<std::pair<std::string, std::pair<std::string, bool>>> profiles = {
      {"body only (parts off, no fit)", {"off", false}}, {"total (hands, faces, fit)", {"pipelined", true}}};
  for (const auto& [name, profile] : profiles) {
    ProfileFigures figures;
    if (!RunProfile(args, profile.first, profile.second, &figures)) return 2;
    std::cout << fmt::format("{:<34} {:>10.2f} {:>18.1f} {:>17.1f}\n", name, Median(figures.fps),
                             Median(figures.detect_ms), Median(figures.parts_ms));
  }
  return 0;
}

}  // namespace

void AddBenchProcessCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchProcessArgs>();
  args->process.frames = 30;
  CLI::App* cmd = bench.add_subcommand("process", "Frames per second of tcap process, body only and total, and the "
                                                  "per-view edge cost (medians of several runs)");
  cmd->add_option("--calibration", args->process.calibration, "Calibration of the rig")
      ->default_val("examples/pose2sim-single/Calib.qca.txt")->check(CLI::ExistingFile);
  cmd->add_option("--videos", args->process.inputs, "Videos (a folder named by camera, or one per camera)")
      ->default_val(std::vector<std::string>{"examples/pose2sim-single/videos"});
  cmd->add_option("--frames", args->process.frames, "Frames per run")->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "Runs per profile")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->process.threads, "Cameras detected at once (0: one per core)")
      ->capture_default_str();
  cmd->add_option("--models", args->process.detectors.models, "The folder tcap models import wrote");
  cmd->callback([action, args] { *action = [args] { return RunBenchProcess(*args); }; });
}

}  // namespace tcap
