#pragma once
/// @file `tcap calibration convert IN OUT`: reads a calibration in any format LoadCalibration
/// knows (common/io/calibration_io.h) and writes it in the format of OUT's extension.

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

/// Adds `calibration convert IN OUT` to `app` (command.h).
void AddCalibrationCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
