#pragma once
/// @file `tcap report RUN`: the ground-truth-free quality report of a run folder written
/// by `tcap process` or `tcap cluster` (fusion/quality/quality_report.h): reprojection
/// error per camera and joint, bone-length CV, left/right asymmetry, jitter, the track
/// timeline and the hand/face observation rates, as JSON, a printed table and PNG plots.

#include <ostream>
#include <string>

#include "fusion/quality/quality_report.h"
#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Arguments of RunReport.
struct ReportArgs {
  std::string run_dir;  ///< the run folder: RUN/run.tcaprec, optionally RUN/inputs.json
  std::string json;     ///< report file (empty: RUN/report/quality.json)
  std::string plots;    ///< folder of the PNG plots (empty: RUN/report)
  /// Frame rate (Hz); 0: RUN/inputs.json's, else the recording's capture times, else
  /// unknown (no jitter figures).
  double fps = 0;
  quality::QualityOptions options;  ///< matching gate and pooling (defaults documented there)
};

/// The inputs of the report from a run folder: every frame with detections, skeletons or
/// part observations in RUN/run.tcaprec, and the frame rate as ReportArgs::fps says
/// (`fps_source` is set to "--fps", "inputs.json", "capture times" or "unknown").
/// Recording warnings (a cut file) and a manifest whose cameras differ from the
/// recording's go to `err`.
/// @throws IoError naming the file for a missing folder, recording or header, and for a
/// corrupt recording or manifest.
quality::QualityInputs LoadRunForReport(const std::string& run_dir, double fps, std::string* fps_source,
                                        std::ostream& err);

/// Runs the report: writes the JSON and plots, prints the table, the files written and,
/// last, QualitySummaryLine. Returns 0, or 2 with a message on `err` for a missing or
/// corrupt run file, invalid options or outputs that cannot be written.
int RunReport(const ReportArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap report RUN [--json F] [--plots DIR] [--fps HZ]` (see command.h).
void AddReportCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
