#include "orchestration/process/replay.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>
#include <memory>

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "common/io/keypoints3d_io.h"
#include "common/body_model/builtin_model.h"
#include "common/occupancy/mask_exr.h"
#include "fusion/pipeline/fusion_pipeline.h"
#include "orchestration/process/recorded_sequence.h"
#include "orchestration/nodes/option_checks.h"
#include "orchestration/process/progress.h"
#include "common/metrics/stopwatch.h"

namespace tcap {

namespace {

/// What the replay measures and collects over its frames.
struct ReplayTally {
  std::set<int> ids;
  double association_ms = 0, feedback_ms = 0;
};

/// Runs frame f through the pipeline and writes its skeletons to `folder`. With feedback,
/// the association is weighted by the previous frame's `maps`, and the people are then
/// fitted and this frame's masks rendered into `maps` (and dumped when asked).
void ReplayFrame(const ReplayArgs& args, const RecordedSequence& sequence, int f, const std::filesystem::path& folder,
                 FusionPipeline* pipeline, std::vector<OccupancyMap>* maps, ReplayTally* tally) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Skeleton3D> people;
  if (args.feedback) {
    FrameDetections frame = sequence.frames[f];
    AttachMaps(*maps, &frame);
    people = pipeline->Associate(frame);
  } else {
    people = pipeline->Associate(sequence.frames[f]);
  }
  const auto t1 = std::chrono::steady_clock::now();
  tally->association_ms += Milliseconds(t1 - t0);
  if (args.feedback) {
    *maps = pipeline->Fit(sequence.frame_ids[f], people, {}).maps;
    tally->feedback_ms += MillisecondsSince(t1);
    if (!args.dump_masks.empty())
      for (size_t c = 0; c < maps->size(); ++c)
        WriteMaskExr(MaskExrPath(args.dump_masks, sequence.frame_ids[f], static_cast<int>(c)), (*maps)[c]);
  }
  for (const auto& p : people) tally->ids.insert(p.id);
  WriteKeypoints3D((folder / Keypoints3DFileName(static_cast<int>(sequence.frame_ids[f]))).string(), people);
}

}  // namespace

int RunReplay(const ReplayArgs& args, std::ostream& out, std::ostream& err) {
  std::optional<RecordedSequence> sequence =
      args.recording.empty() ? LoadRecordedSequence(args.calibration, args.detections, "tcap replay", err)
                             : LoadRecording(args.recording, "tcap replay", err);
  if (!sequence) return 2;
  const int total = static_cast<int>(sequence->frames.size());
  const int first = std::max(0, args.first_frame);
  const int last = args.last_frame < 0 ? total - 1 : std::min(args.last_frame, total - 1);
  if (first > last) {
    err << fmt::format("tcap replay: frame range {}..{} is empty (the sequence has {} frames)\n", args.first_frame,
                       args.last_frame, total);
    return 2;
  }
  const std::filesystem::path folder = std::filesystem::path(args.out) / "keypoints3d";
  std::filesystem::create_directories(folder);

  FusionPipelineOptions pipeline_options;
  pipeline_options.association = args.options;
  if (args.feedback) pipeline_options = BodyFeedbackOptions(args.options);  // no hands or faces here
  FusionPipeline pipeline(BuiltinBodyModel(), sequence->cameras, pipeline_options);
  if (!args.dump_masks.empty()) {
    if (!args.feedback) {
      err << "tcap replay: --dump-masks needs --feedback\n";
      return 2;
    }
    std::filesystem::create_directories(args.dump_masks);
  }
  std::vector<OccupancyMap> maps;
  ReplayTally tally;
  ProgressBar progress("replay", last - first + 1);
  const auto start = std::chrono::steady_clock::now();
  for (int f = first; f <= last; ++f) {
    ReplayFrame(args, *sequence, f, folder, &pipeline, &maps, &tally);
    progress.Update(f - first + 1);
  }
  progress.Finish();
  const int processed = last - first + 1;
  const double wall_ms = MillisecondsSince(start);
  out << fmt::format("replay: {} frames, {} cameras, {} people (ids), {:.2f} ms/frame association+tracking, "
                     "{}{:.2f} ms/frame total, output {}\n",
                     processed, sequence->cameras.size(), tally.ids.size(), tally.association_ms / processed,
                     args.feedback ? fmt::format("{:.2f} ms/frame feedback (fit + masks), ", tally.feedback_ms / processed) : "",
                     wall_ms / processed, folder.string());
  return 0;
}

void AddReplayCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand("replay", "Run the body pipeline over a recorded sequence");
  auto* calibration =
      cmd->add_option("--calibration", args->calibration, "Calibration (4D-association JSON or OpenCV YAML)")
          ->check(CLI::ExistingFile);
  auto* detections =
      cmd->add_option("--detections", args->detections,
                      "Folder of detections: <camera>.txt (4D-association) or <camera>/*_keypoints.json (OpenPose)")
          ->check(CLI::ExistingDirectory);
  auto* recording = cmd->add_option("--recording", args->recording, "A tcap recording of a live run (holds the rig)")
                        ->check(CLI::ExistingFile);
  calibration->needs(detections);
  detections->needs(calibration);
  recording->excludes(calibration)->excludes(detections);
  cmd->add_option("--out", args->out, "Output folder (keypoints3d/NNNNNN.json are written in it)")->required();
  cmd->add_option("--first-frame", args->first_frame, "First frame to process")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--last-frame", args->last_frame, "Last frame to process (inclusive, -1 = end)")
      ->capture_default_str();
  cmd->add_option("--fps", args->options.frame_rate_hz, "Frame rate of the sequence (Hz)")
      ->check(FiniteAbove(0))->capture_default_str();
  cmd->add_flag("!--no-smoothing", args->options.smoothing, "Disable temporal smoothing of the joints");
  cmd->add_flag("--feedback", args->feedback,
                "Fit bodies, render visibility masks and weigh the next frame's tracking edges with them (Eq. 6)");
  cmd->add_option("--dump-masks", args->dump_masks,
                  "With --feedback: write each frame's masks as OpenEXR (tau per person) to DIR/<frame>_<camera>.exr");
  cmd->add_option("--smoothing-cutoff", args->options.smoothing_filter.min_cutoff_hz,
                  "1-euro filter cutoff at rest (Hz); lower is smoother")
      ->check(FiniteAbove(0))->capture_default_str();
  cmd->add_option("--smoothing-beta", args->options.smoothing_filter.beta,
                  "1-euro filter speed coefficient (s/m); higher follows fast motion better")
      ->check(FiniteRange(0, std::numeric_limits<double>::infinity()))->capture_default_str();
  cmd->callback([action, args] {
    *action = [args] {
      if (args->recording.empty() && args->detections.empty()) {
        std::cerr << "tcap replay: give --calibration and --detections, or --recording\n";
        return 2;
      }
      PrepareOutputFolder(args->out, "--out");
      if (!args->dump_masks.empty()) PrepareOutputFolder(args->dump_masks, "--dump-masks");
      return RunReplay(*args, std::cout, std::cerr);
    };
  });
}

}  // namespace tcap
