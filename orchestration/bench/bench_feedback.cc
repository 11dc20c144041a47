#include "orchestration/bench/bench_feedback.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include "common/body_model/builtin_model.h"
#include "common/dds/convert.h"
#include "synthetic/total_world.h"
#include "common/dds/mask_message.h"
#include "fusion/feedback/render_occupancy.h"
#include "fusion/quality/sample_statistics.h"
#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

/// The per-frame times of the feedback's steps (ms), and what the masks weigh on the wire.
struct FeedbackTimes {
  std::vector<double> frame_ms, render_ms, encode_ms;
  size_t wire_bytes = 0, masks = 0;
};

/// The first `people` true bodies of frame t, as if fitted exactly.
std::vector<FittedBody> TruthAsFitted(const TotalWorld& world, int t, int people) {
  std::vector<FittedBody> bodies;
  for (const TotalTruth& truth : world.Truth(t)) {
    if (static_cast<int>(bodies.size()) == people) break;
    FittedBody body;
    body.id = truth.id;
    body.params = truth.params;  // fitted = truth
    bodies.push_back(body);
  }
  return bodies;
}

/// Renders frame t's masks of `bodies` in every view and encodes them, timing both.
void TimeFeedbackFrame(const BodyModel& model, const TotalWorld& world, const std::vector<FittedBody>& bodies, int t,
                       const OccupancyOptions& occupancy, FeedbackTimes* times) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<OccupancyMap> maps = RenderOccupancy(model, world.cameras(), bodies, occupancy);
  const auto t1 = std::chrono::steady_clock::now();
  for (size_t c = 0; c < maps.size(); ++c) {
    dds::Header header;
    header.camera_id = static_cast<int>(c);
    header.frame_id = static_cast<uint64_t>(t);
    auto wire = dds::ToWire(MaskFromOccupancy(maps[c], world.cameras()[c], header));
    times->wire_bytes += wire->labels._length;
    ++times->masks;
  }
  const auto t2 = std::chrono::steady_clock::now();
  times->render_ms.push_back(Milliseconds(t1 - t0));
  times->encode_ms.push_back(Milliseconds(t2 - t1));
  times->frame_ms.push_back(Milliseconds(t2 - t0));
}

/// The medians and 90th percentiles of the steps, and the mean mask size.
void PrintFeedbackReport(const BenchFeedbackArgs& args, const std::string& scenario, const Camera& camera,
                         const OccupancyOptions& occupancy, const FeedbackTimes& times, std::ostream& out) {
  out << fmt::format("bench feedback: {} views x {} people ({} scenario, {} x {} images, mask scale {}), {} frames, one core\n",
                     args.views, args.people, scenario, camera.width(), camera.height(), occupancy.scale, args.repeats);
  out << fmt::format("  pose + render + distance transforms: median {:.2f} ms, p90 {:.2f} ms\n",
                     Quantile(times.render_ms, 0.5), Quantile(times.render_ms, 0.9));
  out << fmt::format("  mask encoding (RLE ToWire):          median {:.2f} ms, p90 {:.2f} ms\n",
                     Quantile(times.encode_ms, 0.5), Quantile(times.encode_ms, 0.9));
  out << fmt::format("  per frame, all views:                median {:.2f} ms, p90 {:.2f} ms\n",
                     Quantile(times.frame_ms, 0.5), Quantile(times.frame_ms, 0.9));
  out << fmt::format("  encoded labels: {:.0f} bytes per mask on average\n",
                     static_cast<double>(times.wire_bytes) / static_cast<double>(std::max<size_t>(times.masks, 1)));
}

}  // namespace

int RunBenchFeedback(const BenchFeedbackArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.views < 1 || args.people < 1 || args.repeats < 1) {
      err << "tcap bench feedback: --views, --people and --repeats must be >= 1\n";
      return 2;
    }
    TotalWorldOptions world_options;
    world_options.scenario = args.people <= 4 ? "interaction" : "crowd";
    world_options.frame_count = args.repeats;
    world_options.rig.camera_count = args.views;
    world_options.seed = args.seed;
    const BodyModel& model = BuiltinBodyModel();
    const TotalWorld world(model, world_options);
    if (args.people > world.person_count()) {
      err << fmt::format("tcap bench feedback: the {} scenario has {} people\n", world_options.scenario,
                         world.person_count());
      return 2;
    }
    const OccupancyOptions occupancy;  // the fusion node's defaults
    FeedbackTimes times;
    for (int t = 0; t < args.repeats; ++t) {
      TimeFeedbackFrame(model, world, TruthAsFitted(world, t, args.people), t, occupancy, &times);
    }
    PrintFeedbackReport(args, world_options.scenario, world.cameras().front(), occupancy, times, out);
    return 0;
  } catch (const std::exception& e) {
    err << "tcap bench feedback: " << e.what() << "\n";
    return 2;
  }
}

void AddBenchFeedbackCommand(CLI::App& bench, CommandAction* action) {
  auto args = std::make_shared<BenchFeedbackArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "feedback", "Per-frame cost of the feedback masks: posing, rendering, distance transforms, encoding");
  cmd->add_option("--views", args->views, "Cameras")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--people", args->people, "People (at most 7)")->capture_default_str()->check(CLI::Range(1, 7));
  cmd->add_option("--repeats", args->repeats, "Frames timed")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Seed of the synthetic world")->capture_default_str();
  cmd->callback([action, args] { *action = [args] { return RunBenchFeedback(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap
