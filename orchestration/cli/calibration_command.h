#pragma once
/// @file `tcap calibration ...`: the rig's calibration files. `convert IN OUT` reads a
/// calibration in any format LoadCalibration knows (common/io/calibration_io.h) and writes it
/// in the format of OUT's extension; `check` tells from a run's detections whether every
/// camera still sits where its calibration says (calibration/check).

#include <ostream>
#include <string>

#include "orchestration/cli/command.h"

namespace CLI {
class App;
}  // namespace CLI

namespace tcap {

/// Arguments of RunCalibrationConvert.
struct CalibrationConvertArgs {
  std::string in;   ///< .json, .yml/.yaml/.xml, .toml or .qca.txt
  std::string out;  ///< .json, .yml/.yaml/.xml or .toml
};

/// Converts `args.in` to `args.out`, printing one line per camera (name, image size, fx and
/// the height of its centre, world z) and, for Qualisys files, the skipped marker-only
/// cameras, then what it wrote; all printed once OUT is written, so a failed write prints
/// only the error. Returns 0 on success, 2 with the reader's or writer's
/// message on `err` for bad input (unknown extension, malformed file, unwritable output).
int RunCalibrationConvert(const CalibrationConvertArgs& args, std::ostream& out, std::ostream& err);

/// Arguments of RunCalibrationCheck.
struct CalibrationCheckArgs {
  std::string recording;    ///< a tcap recording (tcap process --record, a cluster run)
  std::string detections;   ///< or a folder of synchronised detections (LoadDetectionSequence)
  /// The rig to check (any calibration format); with a recording it replaces the recording's
  /// own rig and must name the same cameras in the same order. Required with detections.
  std::string calibration;
  std::string json;         ///< every window of every camera as JSON (empty: none)
  bool windows = false;     ///< print every window, not only the per-camera summary
  int window_frames = 50;   ///< CalibrationCheckOptions::window_frames
  double min_score = 0.5;   ///< CalibrationCheckOptions::min_score
};

/// Checks the rig against the detections (CheckSequence) and prints one line per camera
/// (windows judged, median of the window medians, of the window p90s, residuals counted,
/// median and largest window shift, state), with args.windows every window, and for each
/// camera flagged as moved a line saying from which frame, its shift before and after, and
/// how to recalibrate it. Writes args.json when given.
/// Returns 0 when every camera is consistent, 1 when a camera is flagged, 2 with the reason
/// on `err` for bad input (unreadable or malformed files, named; cameras that do not match;
/// fewer than 3 cameras; no frames; invalid options; an unwritable JSON file).
int RunCalibrationCheck(const CalibrationCheckArgs& args, std::ostream& out, std::ostream& err);

/// Adds `calibration convert IN OUT` and `calibration check` to `app` (command.h).
void AddCalibrationCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
