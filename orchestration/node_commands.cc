#include "orchestration/node_commands.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "fusion/node/fusion_node.h"

namespace tcap {
/// Writes `summary` to `path` when one was asked for.
void WriteNodeSummary(const std::string& path, const nlohmann::json& summary) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write the summary to " + path);
  out << summary.dump(2) << "\n";
}

void AddSyntheticRigFlags(CLI::App& app, SyntheticRigArgs* args) {
  app.add_option("--synthetic-cameras", args->cameras, "Use the synthetic world with this many cameras as the rig");
  app.add_option("--synthetic-people", args->people, "People in the synthetic world")->capture_default_str();
  app.add_option("--synthetic-seed", args->seed, "Seed of the synthetic world")->capture_default_str();
  app.add_option("--synthetic-frames", args->frames, "Frames of the synthetic world")->capture_default_str();
}

void AddSyntheticTotalFlag(CLI::App& app, SyntheticTotalArgs* args) {
  app.add_option("--synthetic-total", args->scenario,
                 "Use the synthetic total-capture world of this scenario (handshake, gestures, ...) as the rig; "
                 "--synthetic-seed, --synthetic-frames and --synthetic-cameras (a camera count override) apply");
}

SyntheticTotalArgs CompleteTotalArgs(SyntheticTotalArgs total, const SyntheticRigArgs& rig, double fps) {
  total.seed = rig.seed;
  total.frames = rig.frames;
  total.cameras = rig.cameras;
  total.fps = fps;
  return total;
}

std::vector<Camera> NodeRigCameras(const SyntheticTotalArgs& total, const SyntheticRigArgs& synthetic,
                                   const std::string& calibration) {
  if (total.enabled()) return SyntheticTotalCameras(total);
  return synthetic.enabled() ? SyntheticRigCameras(synthetic) : LoadCalibration(calibration);
}

namespace {

/// The exit status of a finished fusion run, with the warnings it deserves.
int FusionVerdict(const FusionRunSummary& s, double deadline_ms, std::ostream& err) {
  if (s.views_expected > 0 && 2 * s.views_missing > s.views_expected)
    err << fmt::format("tcap-fusion: warning: {} of {} views ({:.0f} %) were missing from their frames (deadline {:.0f} "
                       "ms): the results are built from few views. Recorded sources (video files, image folders) "
                       "are taken whole with --recorded (tcap process, or the cluster's video sources)\n",
                       s.views_missing, s.views_expected, 100.0 * s.views_missing / s.views_expected, deadline_ms);
  if (s.frames_with_people > 0) return 0;
  err << fmt::format("tcap-fusion: error: no person was produced in {} frames{}\n", s.frames,
                     s.frames == 0 ? " (no detections arrived: are the edges on the same --domain and --dds-config?)"
                                   : " (check the calibration against the videos, and the edges' logs)");
  return kExitNoPeople;
}


/// The rig fusion runs for: a synthetic world's cameras or the calibration's.
std::vector<Camera> FusionRig(const FusionArgs& args) {
  SyntheticRigArgs synthetic = args.synthetic;
  synthetic.fps = args.fps;
  return NodeRigCameras(CompleteTotalArgs(args.total, synthetic, args.fps), synthetic, args.calibration);
}

FusionNodeOptions FusionOptions(const FusionArgs& args) {
  FusionNodeOptions options;
  options.layout = args.layout;
  options.fit = args.fit;
  options.feedback = args.feedback;
  options.dump_masks = args.dump_masks;
  options.out = args.out;
  options.record = args.record;
  options.metrics_address = args.metrics;
  options.expected_frames = args.frames;
  options.idle_timeout_s = args.idle_timeout_s;
  options.assembly.deadline_ms = args.deadline_ms;
  options.recorded = args.recorded;
  options.expect_parts = args.expect_parts;
  if (args.stall_s > 0) options.assembly.stall_ms = args.stall_s * 1000;
  options.association.frame_rate_hz = args.fps;
  options.dds = ParticipantFrom(args.dds);
  return options;
}

/// The lines tcap-fusion prints at the end.
void PrintFusionRun(const FusionArgs& args, const std::vector<Camera>& cameras, const FusionRunSummary& s,
                    std::ostream& out) {
  out << fmt::format("tcap-fusion: {} frames ({} complete), {} malformed samples, processing p50 {:.3f} ms "
                     "max {:.3f} ms, capture-to-skeletons p50 {:.3f} ms p99 {:.3f} ms\n",
                     s.frames, s.complete_frames, s.malformed, s.processing_p50_ms, s.processing_max_ms,
                     s.end_to_end_p50_ms, s.end_to_end_p99_ms);
  out << fmt::format("tcap-fusion: parts: {} observations in {} samples, {} malformed, {} after their fit\n",
                     s.parts_received, s.part_samples, s.parts_malformed, s.parts_after_fit);
  if (args.fit)
    out << fmt::format("tcap-fusion: fit: {} smpl frames, {} bodies, {} hand views, {} face views, {} failures, "
                       "fit p50 {:.1f} ms max {:.1f} ms\n",
                       s.smpl_frames, s.fitted_bodies, s.fit_hand_views, s.fit_face_views, s.fit_failures,
                       s.fit_p50_ms, s.fit_max_ms);
  if (args.feedback)
    out << fmt::format("tcap-fusion: feedback: {} masks published, {} dumped, p50 {:.1f} ms max {:.1f} ms per frame; "
                       "{} views received with tau; {} tracked joints refined by the fitted hands and head\n",
                       s.masks_published, s.masks_dumped, s.mask_p50_ms, s.mask_max_ms, s.views_with_tau,
                       s.joints_refined);
  out << fmt::format("tcap-fusion: {} frames with people, {} of {} views missing ({})\n", s.frames_with_people,
                     s.views_missing, s.views_expected, args.recorded ? "recorded: frames taken whole" : "live");
  out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>9}\n", "camera", "received", "late", "missing", "rejected");
  for (size_t c = 0; c < s.cameras.size(); ++c)
    out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>9}\n", cameras[c].name(), s.cameras[c].received,
                       s.cameras[c].late, s.cameras[c].missing, s.cameras[c].rejected);
}

/// tcap-fusion --summary: the run's figures as JSON (nothing without --summary).
void WriteFusionSummary(const FusionArgs& args, const std::vector<Camera>& cameras, const FusionRunSummary& s) {
  nlohmann::json summary = {{"frames", s.frames},
                            {"complete_frames", s.complete_frames},
                            {"frames_with_people", s.frames_with_people},
                            {"views_missing", s.views_missing},
                            {"views_expected", s.views_expected},
                            {"late_warnings", s.late_warnings},
                            {"recorded", args.recorded},
                            {"malformed", s.malformed},
                            {"processing_p50_ms", s.processing_p50_ms},
                            {"processing_max_ms", s.processing_max_ms},
                            {"end_to_end_p50_ms", s.end_to_end_p50_ms},
                            {"end_to_end_p99_ms", s.end_to_end_p99_ms},
                            {"part_samples", s.part_samples},
                            {"parts_received", s.parts_received},
                            {"parts_malformed", s.parts_malformed},
                            {"parts_after_fit", s.parts_after_fit},
                            {"smpl_frames", s.smpl_frames},
                            {"fitted_bodies", s.fitted_bodies},
                            {"fit_hand_views", s.fit_hand_views},
                            {"fit_face_views", s.fit_face_views},
                            {"fit_failures", s.fit_failures},
                            {"fit_p50_ms", s.fit_p50_ms},
                            {"fit_max_ms", s.fit_max_ms},
                            {"views_with_tau", s.views_with_tau},
                            {"masks_published", s.masks_published},
                            {"masks_dumped", s.masks_dumped},
                            {"joints_refined", s.joints_refined},
                            {"mask_p50_ms", s.mask_p50_ms},
                            {"mask_max_ms", s.mask_max_ms},
                            {"cameras", nlohmann::json::array()}};
  for (size_t c = 0; c < s.cameras.size(); ++c)
    summary["cameras"].push_back({{"name", cameras[c].name()},
                                  {"received", s.cameras[c].received},
                                  {"late", s.cameras[c].late},
                                  {"missing", s.cameras[c].missing},
                                  {"rejected", s.cameras[c].rejected}});
  WriteNodeSummary(args.summary, summary);
}

}  // namespace

int RunFusionCommand(const FusionArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<Camera> cameras = FusionRig(args);
    FusionNode node(FusionOptions(args), cameras);
    const FusionRunSummary s = node.Run(StopOnSignals());
    PrintFusionRun(args, cameras, s, out);
    WriteFusionSummary(args, cameras, s);
    return FusionVerdict(s, args.deadline_ms, err);
  } catch (const std::exception& e) {
    err << "tcap-fusion: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
