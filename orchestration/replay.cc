#include "orchestration/replay.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "common/io/keypoints3d_io.h"
#include "common/body_model/builtin_model.h"
#include "fusion/feedback/mask_exr.h"
#include "fusion/pipeline/fusion_pipeline.h"
#include "orchestration/recorded_sequence.h"
#include "orchestration/progress.h"

namespace tcap {

int RunReplay(const ReplayArgs& args, std::ostream& out, std::ostream& err) {
  std::optional<RecordedSequence> sequence =
      args.recording.empty() ? LoadRecordedSequence(args.calibration, args.detections, "tcap replay", err)
                             : LoadRecording(args.recording, "tcap replay", err);
  if (!sequence) return 2;
  const std::vector<Camera>& cameras = sequence->cameras;
  const std::vector<FrameDetections>& frames = sequence->frames;
  const int total = static_cast<int>(frames.size());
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
  FusionPipeline pipeline(BuiltinBodyModel(), cameras, pipeline_options);
  std::vector<OccupancyMap> maps;
  if (!args.dump_masks.empty()) {
    if (!args.feedback) {
      err << "tcap replay: --dump-masks needs --feedback\n";
      return 2;
    }
    std::filesystem::create_directories(args.dump_masks);
  }
  double feedback_ms = 0;
  ProgressBar progress("replay", last - first + 1);
  std::set<int> ids;
  double association_ms = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int f = first; f <= last; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Skeleton3D> people;
    if (args.feedback) {
      FrameDetections frame = frames[f];
      AttachMaps(maps, &frame);
      people = pipeline.Associate(frame);
    } else {
      people = pipeline.Associate(frames[f]);
    }
    const auto t1 = std::chrono::steady_clock::now();
    association_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (args.feedback) {
      maps = pipeline.Fit(sequence->frame_ids[f], people, {}).maps;
      feedback_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      if (!args.dump_masks.empty())
        for (size_t c = 0; c < maps.size(); ++c)
          WriteMaskExr(MaskExrPath(args.dump_masks, sequence->frame_ids[f], static_cast<int>(c)), maps[c]);
    }
    for (const auto& p : people) ids.insert(p.id);
    WriteKeypoints3D((folder / Keypoints3DFileName(static_cast<int>(sequence->frame_ids[f]))).string(), people);
    progress.Update(f - first + 1);
  }
  progress.Finish();
  const int processed = last - first + 1;
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out << fmt::format("replay: {} frames, {} cameras, {} people (ids), {:.2f} ms/frame association+tracking, "
                     "{}{:.2f} ms/frame total, output {}\n",
                     processed, cameras.size(), ids.size(), association_ms / processed,
                     args.feedback ? fmt::format("{:.2f} ms/frame feedback (fit + masks), ", feedback_ms / processed) : "",
                     wall_ms / processed, folder.string());
  return 0;
}

}  // namespace tcap
