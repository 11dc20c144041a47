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
}

}  // namespace tcap
