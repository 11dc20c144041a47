#include "orchestration/cli/report_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "common/io/io_error.h"
#include "orchestration/process/run_manifest.h"
#include "common/recording/recording_reader.h"
#include "fusion/quality/quality_json.h"
#include "fusion/quality/quality_plots.h"
#include "fusion/quality/quality_table.h"
#include "fusion/quality/sample_statistics.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

/// The frame rate the capture times imply: 1 s over the median time per frame between
/// consecutive recorded frames (0 when fewer than two frames carry a capture time).
double FrameRateFromCaptureTimes(const RecordingReader& reader) {
  std::map<std::int64_t, std::int64_t> capture_ns;  // frame id -> first capture time seen
  for (const RecordedSampleInfo& s : reader.Samples())
    if (s.capture_time_ns > 0) capture_ns.emplace(s.frame_id, s.capture_time_ns);
  std::vector<double> frame_ns;
  for (auto it = capture_ns.begin(); it != capture_ns.end() && std::next(it) != capture_ns.end(); ++it) {
    const auto next = std::next(it);
    frame_ns.push_back(static_cast<double>(next->second - it->second) / static_cast<double>(next->first - it->first));
  }
  const double median = Median(frame_ns);
  return median > 0 ? 1e9 / median : 0.0;
}

/// The manifest's frame rate (0 when there is no manifest or it does not know); warns
/// when its cameras are not the recording's.
double ManifestFrameRate(const std::string& run_dir, const std::vector<Camera>& cameras, std::ostream& err) {
  const std::string path = RunManifestPath(run_dir);
  if (!fs::exists(path)) return 0.0;
  const RunManifest manifest = ReadRunManifest(path);
  bool same = manifest.cameras.size() == cameras.size();
  for (std::size_t c = 0; same && c < cameras.size(); ++c) same = manifest.cameras[c].name == cameras[c].name();
  if (!same) err << "tcap report: warning: " << path << " lists other cameras than the recording; using its fps anyway\n";
  return manifest.fps;
}

/// Adds the recording's detections, skeletons and parts to `frames` by frame id; returns
/// the number of skeletons samples.
std::size_t ReadFrames(const RecordingReader& reader, std::map<std::int64_t, quality::QualityFrame>* frames) {
  auto frame = [&](std::int64_t id) -> quality::QualityFrame& {
    quality::QualityFrame& f = (*frames)[id];
    f.frame_id = id;
    return f;
  };
  const std::vector<std::int64_t> detection_ids = reader.DetectionFrameIds();
  std::vector<FrameDetections> detections = reader.DetectionsByFrame();
  for (std::size_t i = 0; i < detection_ids.size(); ++i) frame(detection_ids[i]).views = std::move(detections[i]);
  std::map<std::int64_t, bool> has_skeletons;
  std::vector<RecordedSkeletons> skeletons = reader.Skeletons();
  for (RecordedSkeletons& s : skeletons)
    if (!has_skeletons[s.frame_id]) {  // of two samples for a frame the first stands, as for detections
      has_skeletons[s.frame_id] = true;
      frame(s.frame_id).people = std::move(s.people);
    }
  const std::vector<std::int64_t> part_ids = reader.PartFrameIds();
  const std::vector<FrameParts> parts = reader.PartsByFrame();
  for (std::size_t i = 0; i < part_ids.size(); ++i)
    for (const std::vector<PartObservation>& view : parts[i])
      frame(part_ids[i]).parts.insert(frame(part_ids[i]).parts.end(), view.begin(), view.end());
  return skeletons.size();
}

std::string Recording(const std::string& run_dir) { return (fs::path(run_dir) / "run.tcaprec").string(); }

}  // namespace

quality::QualityInputs LoadRunForReport(const std::string& run_dir, double fps, std::string* fps_source,
                                        std::ostream& err) {
  if (!fs::is_directory(run_dir))
    throw IoError(run_dir + ": no such run folder (give the --out folder of tcap process or tcap cluster)");
  const std::string path = Recording(run_dir);
  if (!fs::exists(path))
    throw IoError(path + ": missing: a run folder of tcap process or tcap cluster holds run.tcaprec");
  const RecordingReader reader(path);
  for (const std::string& warning : reader.warnings()) err << "tcap report: warning: " << warning << "\n";
  if (!reader.has_header()) throw IoError(path + ": the file was cut before its header was whole: nothing to report");
  quality::QualityInputs inputs;
  inputs.cameras = reader.cameras();
  inputs.layout = reader.layout();
  inputs.parts_recorded = !reader.PartFrameIds().empty();
  std::map<std::int64_t, quality::QualityFrame> frames;
  const std::size_t skeleton_samples = ReadFrames(reader, &frames);
  for (auto& [id, frame] : frames) inputs.frames.push_back(std::move(frame));
  if (skeleton_samples == 0) err << "tcap report: warning: " << path << " holds no 3D skeletons (did fusion run?)\n";
  *fps_source = "--fps";
  if (fps <= 0 && (fps = ManifestFrameRate(run_dir, inputs.cameras, err)) > 0) *fps_source = "inputs.json";
  if (fps <= 0 && (fps = FrameRateFromCaptureTimes(reader)) > 0) *fps_source = "capture times";
  if (fps <= 0) *fps_source = "unknown";
  inputs.fps = std::max(fps, 0.0);
  return inputs;
}

int RunReport(const ReportArgs& args, std::ostream& out, std::ostream& err) {
  try {
    args.options.Validate();
    std::string fps_source;
    const quality::QualityInputs inputs = LoadRunForReport(args.run_dir, args.fps, &fps_source, err);
    const quality::QualityReport report = quality::ComputeQualityReport(inputs, args.options);
    const fs::path report_dir = fs::path(args.run_dir) / "report";
    const std::string json = args.json.empty() ? (report_dir / "quality.json").string() : args.json;
    const std::string plots = args.plots.empty() ? report_dir.string() : args.plots;
    quality::WriteQualityReportJson(json, report);
    const std::vector<std::string> pngs = quality::WriteQualityPlots(report, plots);
    quality::PrintQualityTable(report, out);
    out << "frame rate: " << (inputs.fps > 0 ? fmt::format("{:g} Hz", inputs.fps) : "unknown") << " (" << fps_source
        << ")\nwrote " << json << " and " << pngs.size() << " plots in " << plots << "\n";
    out << quality::QualitySummaryLine(report) << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "tcap report: " << e.what() << "\n";
    return 2;
  }
}

void AddReportCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "Quality of a run without ground truth: reprojection, bones, jitter, tracks");
  cmd->add_option("RUN", args->run_dir, "Run folder of tcap process or tcap cluster (holds run.tcaprec)")->required();
  cmd->add_option("--json", args->json, "Report file (default RUN/report/quality.json)");
  cmd->add_option("--plots", args->plots, "Folder of the PNG plots (default RUN/report)");
  cmd->add_option("--fps", args->fps, "Frame rate (Hz; default: RUN/inputs.json, else the capture times)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args, action] { *action = [args] { return RunReport(*args, std::cout, std::cerr); }; });
}

}  // namespace tcap
