#pragma once
/// @file `tcap process`: the commonest job in one command. A rig's synchronised videos (or
/// image folders) in; skeletons, SMPL-X bodies, a recording, a quality report and pictures
/// out. The edge pipeline of every camera (EdgePipeline: body network, hand and face
/// bootstrapping) and the fusion pipeline (FusionPipeline: association, refinement, fit,
/// feedback maps) run in one process without transport, cameras in parallel, frame by
/// frame in the same lockstep order as a recorded cluster run (FusionNodeOptions::recorded),
/// and with the same values: every exchange between the two sides goes through the DDS
/// message conversion the cluster uses (floats on the wire), so both give the same output.

#include <ostream>
#include <string>
#include <vector>

#include "orchestration/cluster/cluster_config.h"
#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Arguments of RunProcess.
struct ProcessArgs {
  std::string calibration;          ///< any format LoadCalibration reads
  std::vector<std::string> inputs;  ///< a folder of videos / image folders, or one per camera (MatchCameraInputs)
  std::vector<int> offsets;         ///< per camera, rig order (empty: all 0)
  std::string out;                  ///< run folder
  /// Hand and face bootstrapping: "off", "sync" or "pipelined" (PartMode).
  std::string parts = "pipelined";
  bool fit = true;                  ///< SMPL-X bodies (needs parts other than off for hands and faces)
  bool feedback = false;            ///< visibility masks of the fits as the next frame's priors
  DetectorsConfig detectors;        ///< the networks, as a cluster's `detectors:` block (models: build/models)
  double fps = 0;                   ///< the inputs' frame rate (0: the first video's, else 25)
  int first_frame = 0;              ///< first rig frame
  int frames = -1;                  ///< rig frames to process (-1: up to the shortest input's end)
  int threads = 0;                  ///< cameras detected at once (0: the machine's cores)
  bool smoothing = true;            ///< temporal smoothing of the tracked joints (AssociationOptions::smoothing)
  bool report = true;               ///< write the quality report at the end (tcap report)
  bool render = false;              ///< write overlay videos, the mosaic and a contact sheet (tcap render)
};

/// Runs the pipelines over every frame and writes, in `out`: keypoints3d/NNNNNN.json,
/// smpl/NNNNNN.json (fit), run.tcaprec (the detections, parts and skeletons, for replay,
/// report and render), inputs.json (RunManifest), summary.json; prints progress and a
/// summary. Returns 0, 2 for unusable input (the message names the file and the fix), or
/// 3 when no person was found in any frame.
int RunProcess(const ProcessArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap process` (command.h).
void AddProcessCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
