#include "orchestration/cli/calibration_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>
#include <vector>

#include "common/io/calibration_io.h"
#include "common/io/calibration_qualisys.h"

namespace tcap {

int RunCalibrationConvert(const CalibrationConvertArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const CalibrationFormat in_format = CalibrationFormatOf(args.in);
    const CalibrationFormat out_format = CalibrationFormatOf(args.out);
    // Qualisys files hold marker-only cameras too: say which were left out.
    std::vector<std::string> skipped;
    const std::vector<Camera> cameras =
        in_format == CalibrationFormat::kQualisys ? LoadCalibrationQualisys(args.in, &skipped) : LoadCalibration(args.in);
    SaveCalibration(args.out, cameras);
    out << fmt::format("read {} cameras from {} ({})\n", cameras.size(), args.in, CalibrationFormatName(in_format));
    for (const Camera& c : cameras) {
      out << fmt::format("  {:<12} {} x {}  fx {:.1f} px  centre {:.2f} m high\n", c.name(), c.width(), c.height(),
                         c.K()(0, 0), c.center().z());
    }
    for (const std::string& s : skipped) out << "  skipped " << s << ": not a video camera\n";
    out << fmt::format("wrote {} cameras to {} ({})\n", cameras.size(), args.out, CalibrationFormatName(out_format));
    return 0;
  } catch (const std::exception& e) {
    err << "tcap calibration convert: " << e.what() << "\n";
    return 2;
  }
}

namespace {

void AddCheckCommand(CLI::App& calibration, CommandAction* action) {
  auto args = std::make_shared<CalibrationCheckArgs>();
  CLI::App* check = calibration.add_subcommand(
      "check", "Whether every camera still sits where the calibration says, from a run's detections "
               "(exit 1 when a camera moved)");
  // No CLI11 file checks: a missing file is bad input, exit 2 with the reader's message.
  auto* recording =
      check->add_option("--recording", args->recording, "A tcap recording (tcap process --record, a cluster run)");
  auto* detections = check->add_option(
      "--detections", args->detections,
      "Or synchronised detections: <camera>.txt (4D-association) or <camera>/*_keypoints.json");
  recording->excludes(detections);
  check->add_option("--calibration", args->calibration,
                    "The rig to check (any format); with --recording it replaces the recording's rig");
  check->add_option("--json", args->json, "Write every camera's windows to this JSON file");
  check->add_flag("--windows", args->windows, "Print every window, not only the per-camera summary");
  check->add_option("--window", args->window_frames, "Frames per window")->capture_default_str();
  check->add_option("--min-score", args->min_score, "Detector score a keypoint needs to count")->capture_default_str();
  check->callback([args, action] { *action = [args] { return RunCalibrationCheck(*args, std::cout, std::cerr); }; });
}

}  // namespace

void AddCalibrationCommand(CLI::App& app, CommandAction* action) {
  CLI::App* calibration = app.add_subcommand("calibration", "Camera calibration files");
  calibration->require_subcommand(1);
  auto args = std::make_shared<CalibrationConvertArgs>();
  CLI::App* convert = calibration->add_subcommand(
      "convert", "Convert a calibration between formats, chosen by extension: .json (4D-association), "
                 ".yml/.yaml/.xml (OpenCV/EasyMocap), .toml (Pose2Sim/Anipose), .qca.txt (Qualisys, read only)");
  convert->add_option("in", args->in, "Calibration to read")->required();
  convert->add_option("out", args->out, "Calibration to write")->required();
  convert->callback([args, action] { *action = [args] { return RunCalibrationConvert(*args, std::cout, std::cerr); }; });
  AddCheckCommand(*calibration, action);
}

}  // namespace tcap
