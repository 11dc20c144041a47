#include "orchestration/bench/bench_association.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <algorithm>
#include <fmt/format.h>

#include "common/metrics/latency.h"
#include "fusion/association/four_d_associator.h"
#include "orchestration/bench/bench_association_grid.h"
#include "orchestration/process/recorded_sequence.h"

namespace tcap {

int RunBenchAssociation(const BenchAssociationArgs& args, std::ostream& out, std::ostream& err) {
  std::optional<RecordedSequence> sequence = LoadRecordedSequence(args.calibration, args.detections, "tcap bench association", err);
  if (!sequence) return 2;
  const std::vector<Camera>& cameras = sequence->cameras;
  const std::vector<FrameDetections>& frames = sequence->frames;
  if (frames.empty() || args.repeats < 1) {
    err << "tcap bench association: nothing to run (no frames or --repeats < 1)\n";
    return 2;
  }
  const size_t samples = frames.size() * args.repeats;
  LatencyWindow association(samples), triangulation(samples), tracking(samples), total(samples),
      pass_means(args.repeats);
  for (int r = 0; r < args.repeats; ++r) {
    FourDAssociator associator(cameras, Body25Layout(), args.options);
    double pass_total = 0;
    for (const FrameDetections& frame : frames) {
      AssociationStats stats;
      associator.Process(frame, &stats);
      association.Add(stats.association_ms);
      triangulation.Add(stats.triangulation_ms);
      tracking.Add(stats.tracking_ms);
      const double sum = stats.association_ms + stats.triangulation_ms + stats.tracking_ms;
      total.Add(sum);
      pass_total += sum;
    }
    pass_means.Add(pass_total / frames.size());
  }
  out << fmt::format("bench association: {} frames x {} passes, {} cameras, single thread\n", frames.size(),
                     args.repeats, cameras.size());
  out << fmt::format("{:<15} {:>10} {:>10} {:>10}\n", "stage (ms)", "median", "p90", "max");
  for (const auto& [name, window] : {std::pair<const char*, const LatencyWindow*>{"association", &association},
                                     {"triangulation", &triangulation},
                                     {"tracking", &tracking},
                                     {"total", &total}}) {
    const LatencySummary s = window->Summary();
    out << fmt::format("{:<15} {:>10.3f} {:>10.3f} {:>10.3f}\n", name, s.p50, s.p90, s.max);
  }
  out << fmt::format("mean total per frame, median over passes: {:.3f} ms\n", pass_means.Summary().p50);
  return 0;
}

void AddBenchAssociationCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchAssociationArgs>();
  auto grid = std::make_shared<BenchAssociationGridArgs>();
  auto synthetic = std::make_shared<bool>(false);
  CLI::App* cmd = bench.add_subcommand("association", "Per-frame cost of association + triangulation + tracking");
  cmd->add_option("--calibration", args->calibration, "Calibration file")->check(CLI::ExistingFile);
  cmd->add_option("--detections", args->detections, "Detections folder")->check(CLI::ExistingDirectory);
  cmd->add_option("--repeats", args->repeats, "Passes over the sequence")->capture_default_str();
  cmd->add_flag("--synthetic", *synthetic, "Synthetic world over a grid of views x people instead of a sequence");
  cmd->add_option("--views", grid->views, "--synthetic: camera counts")->capture_default_str()->delimiter(',');
  cmd->add_option("--people", grid->people, "--synthetic: person counts")->capture_default_str()->delimiter(',');
  cmd->add_option("--frames", grid->frames, "--synthetic: frames per cell")->capture_default_str();
  cmd->add_option("--seed", grid->seed, "--synthetic: seed of the world")->capture_default_str();
  cmd->callback([action, args, grid, synthetic] {
    *action = [args, grid, synthetic] {
      if (*synthetic) return RunBenchAssociationGrid(*grid, std::cout, std::cerr);
      if (args->calibration.empty() || args->detections.empty()) {
        std::cerr << "tcap bench association: give --calibration and --detections, or --synthetic\n";
        return 2;
      }
      return RunBenchAssociation(*args, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap
