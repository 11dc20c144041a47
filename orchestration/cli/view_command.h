#pragma once
/// @file `tcap view RUN`: a finished run in the 3D web viewer (fusion/viewer): the people of
/// RUN/keypoints3d and RUN/smpl (meshes posed with the built-in body model), the cameras of
/// the run's calibration (RUN/inputs.json, or --calibration for a `tcap replay` run), the
/// run's summary figures per node (RUN/summary.json), with a timeline and play/pause.

#include <atomic>
#include <memory>
#include <ostream>
#include <string>

#include "fusion/viewer/viewer_server.h"
#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Arguments of RunView.
struct ViewArgs {
  std::string run_dir;             ///< the run folder (positional)
  std::string address = "127.0.0.1:8088";  ///< --address HOST:PORT (port 0: a free one)
  std::string three_dir = viewer::ViewerServerOptions::DefaultThreeDir();  ///< --three: npm folder of three
  std::string token_file;          ///< --token-file: the viewer's token (needed off loopback)
  std::string calibration;         ///< --calibration: overrides RUN/inputs.json's
  double fps = 0;                  ///< --fps playback rate; 0: RUN/inputs.json's, else 25
  double seconds = 0;              ///< --seconds: stop after this long; 0: until Ctrl-C
};

/// Loads the run and starts serving it; the server answers the page's frame requests.
/// @throws IoError or std::invalid_argument naming the file or option for a bad run (no run
/// folder, no calibration, a bad file) or bad options; std::runtime_error when the
/// address cannot be listened on.
std::unique_ptr<viewer::ViewerServer> OpenRunViewer(const ViewArgs& args);

/// Serves the run until `stop` (or args.seconds), printing the page's address on `out`.
/// Returns 0; 2 with a message on `err` for bad input (OpenRunViewer's errors).
int RunView(const ViewArgs& args, const std::atomic<bool>& stop, std::ostream& out, std::ostream& err);

/// Registers `tcap view` (see command.h).
void AddViewCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
