#include "orchestration/nodes/node_commands.h"

// tcap-fusion's command (RunFusionCommand), apart from the edge's (edge_command.cc) so that
// neither node links the other.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/io/calibration_io.h"
#include "common/io/http_access.h"
#include "fusion/node/fusion_node.h"
#include "orchestration/nodes/option_checks.h"
#include "orchestration/nodes/summary_table.h"

namespace tcap {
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


/// The rig fusion runs for: the simulated rig's cameras or the calibration's.
std::vector<Camera> FusionRig(const FusionArgs& args, const SimulatedRig* rig) {
  if (rig) return rig->cameras;
  std::vector<Camera> cameras = LoadCalibration(args.calibration);
  RequireTwoCameras(args.calibration, cameras.size());
  return cameras;
}

FusionNodeOptions FusionOptions(const FusionArgs& args) {
  FusionNodeOptions options;
  options.layout = args.layout;
  options.fit = args.fit;
  options.vmc = args.vmc;
  options.viewer = args.viewer;
  if (!args.viewer_three.empty()) options.viewer_three_dir = args.viewer_three;
  if (!args.viewer_token_file.empty()) options.viewer_token = ReadTokenFile(args.viewer_token_file);
  options.feedback = args.feedback;
  options.dump_masks = args.dump_masks;
  options.out = args.out;
  options.record = args.record;
  options.metrics_address = args.metrics;
  if (!args.metrics_token_file.empty()) options.metrics_token = ReadTokenFile(args.metrics_token_file);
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

/// The run's figures, line by line (the printed lines and --summary's JSON).
SummaryTable FusionSummary(const FusionArgs& args, const FusionRunSummary& s) {
  return {
      {"frames", true,
       {{"frames", s.frames}, {"complete_frames", s.complete_frames}, {"frames_lost", s.frames_lost},
        {"frames_with_people", s.frames_with_people},
        {"views_missing", s.views_missing}, {"views_expected", s.views_expected},
        {"late_warnings", s.late_warnings}, {"recorded", args.recorded}, {"malformed", s.malformed},
        {"out_of_window", s.out_of_window}, {"clock_jumps", s.clock_jumps}}},
      {"latency", true,
       {{"processing_p50_ms", s.processing_p50_ms}, {"processing_max_ms", s.processing_max_ms},
        {"end_to_end_p50_ms", s.end_to_end_p50_ms}, {"end_to_end_p99_ms", s.end_to_end_p99_ms}}},
      {"parts", true,
       {{"part_samples", s.part_samples}, {"parts_received", s.parts_received},
        {"parts_malformed", s.parts_malformed}, {"parts_out_of_window", s.parts_out_of_window},
        {"parts_after_fit", s.parts_after_fit}}},
      {"fit", args.fit,
       {{"smpl_frames", s.smpl_frames}, {"fitted_bodies", s.fitted_bodies}, {"fit_hand_views", s.fit_hand_views},
        {"fit_face_views", s.fit_face_views}, {"fit_failures", s.fit_failures}, {"fit_p50_ms", s.fit_p50_ms, 1},
        {"fit_max_ms", s.fit_max_ms, 1}}},
      {"feedback", args.feedback,
       {{"masks_published", s.masks_published}, {"masks_dumped", s.masks_dumped}, {"mask_p50_ms", s.mask_p50_ms, 1},
        {"mask_max_ms", s.mask_max_ms, 1}, {"views_with_tau", s.views_with_tau},
        {"joints_refined", s.joints_refined}}},
      {"vmc", !args.vmc.empty(), {{"vmc_bundles", s.vmc_bundles}, {"vmc_skipped", s.vmc_skipped}}},
  };
}

/// Each camera's deliveries, one row per camera.
SummaryRows CameraDeliveries(const std::vector<Camera>& cameras, const FusionRunSummary& s) {
  SummaryRows rows;
  for (size_t c = 0; c < s.cameras.size(); ++c)
    rows.push_back({{"name", cameras[c].name()},
                    {"received", s.cameras[c].received},
                    {"late", s.cameras[c].late},
                    {"missing", s.cameras[c].missing},
                    {"lost", c < s.cameras_lost.size() ? s.cameras_lost[c] : int64_t{0}},
                    {"rejected", s.cameras[c].rejected},
                    {"out_of_window", s.cameras[c].out_of_window}});
  return rows;
}

/// Output paths are checked before any sample is taken: a run is not lost at its end.
void CheckFusionOutputs(const FusionArgs& args) {
  if (!args.out.empty()) PrepareOutputFolder(args.out, "--out");
  if (!args.dump_masks.empty()) PrepareOutputFolder(args.dump_masks, "--dump-masks");
  if (!args.record.empty()) CheckOutputFile(args.record, "--record");
  if (!args.summary.empty()) CheckOutputFile(args.summary, "--summary");
}

/// The lines and per-camera table tcap-fusion prints at the end, and its summary JSON (with --summary).
void ReportFusionRun(const FusionArgs& args, const std::vector<Camera>& cameras, const FusionRunSummary& s,
                     std::ostream& out) {
  const SummaryTable table = FusionSummary(args, s);
  const SummaryRows deliveries = CameraDeliveries(cameras, s);
  PrintSummary(table, "tcap-fusion", out);
  PrintSummaryRows(deliveries, out);
  nlohmann::json summary = SummaryJson(table);
  summary["cameras"] = SummaryRowsJson(deliveries);
  WriteNodeSummary(args.summary, summary);
}

}  // namespace

int RunFusionCommand(const FusionArgs& args, std::ostream& out, std::ostream& err, const SimulatedRig* rig) {
  try {
    CheckFusionOutputs(args);
    const std::vector<Camera> cameras = FusionRig(args, rig);
    FusionNodeOptions options = FusionOptions(args);
    if (!options.record.empty()) {
      options.record = UnusedPath(options.record).string();
      if (options.record != args.record)
        err << "tcap-fusion: " << args.record << " exists (a restart, or an earlier run): recording to "
            << options.record << "\n";
    }
    FusionNode node(options, cameras);
    const FusionRunSummary s = node.Run(StopOnSignals());
    ReportFusionRun(args, cameras, s, out);
    return FusionVerdict(s, args.deadline_ms, err);
  } catch (const std::exception& e) {
    err << "tcap-fusion: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
