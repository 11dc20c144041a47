#pragma once
/// @file `tcap export --in RUN --format bvh|trc|glb|fbx`: a run's people as files other
/// tools read (fusion/export/run_export.h): per person RUN/export/person_<id>.bvh (an
/// animated humanoid skeleton for Blender and game engines), .glb or .fbx (the skinned body
/// mesh with that skeleton and its animation) or .trc (the 3D keypoints as markers for
/// OpenSim and Pose2Sim).

#include <ostream>
#include <string>

#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Arguments of RunExport.
struct ExportArgs {
  std::string run_dir;          ///< --in: the run folder (keypoints3d/, smpl/, inputs.json)
  std::string format;           ///< "bvh", "trc", "glb" or "fbx"
  std::string out_dir;          ///< --out; empty: RUN/export
  int person = -1;              ///< --person: one track id; -1: everyone
  std::string units;            ///< "m" or "cm"; empty: the format's (BVH cm, TRC m)
  double fps = 0;               ///< --fps; 0: RUN/inputs.json's
  std::string smplx_model;      ///< --smplx-model: an official SMPL-X .npz; empty: the built-in model
};

/// Exports the run; prints a line per written file (person, frames, joints or markers,
/// how its frames were posed) and the time taken on `out`. Returns 0; 2 with a message on
/// `err` naming the file or option for bad input (no run folder, no frame rate, an unknown
/// format, unit or person, a bad file or SMPL-X model).
int RunExport(const ExportArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap export` (see command.h).
void AddExportCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
