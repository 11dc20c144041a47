#pragma once
/// @file `tcap bench hands`: hand and face bootstrapping on the synthetic total-capture
/// world (Zhang et al., ICCV 2021, Section 4) against a per-wrist baseline: association
/// accuracy of every retained hand and face (right person, right side, per view and frame),
/// the error of the fit that uses them, and the edge's own cost (RoIs, scores, NMS).

#include <ostream>
#include <string>

#include "common/body_model/body_model.h"
#include "synthetic/total_world.h"
#include "edge/bootstrap/bootstrap_options.h"
#include "fusion/fitting/fitting_options.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Where the RoIs of frame t come from.
enum class RoiSource {
  kSynchronous,  ///< the skeletons of frame t (the edge waits one round trip to fusion)
  kPipelined,    ///< frame t - 1's, moved forward by their velocity (no wait)
};

/// One run of the world through association, bootstrapping and fitting.
struct HandBootstrapRun {
  TotalWorldOptions world;
  BootstrapOptions bootstrap;
  FittingOptions fitting;
  RoiSource rois = RoiSource::kSynchronous;
  int warmup_frames = 5;
  std::string progress;  ///< progress bar label (terminal only); empty = none
};

/// What it measured.
struct HandBootstrapResult {
  long hands_retained = 0;   ///< hand observations sent to fusion
  long hands_correct = 0;    ///< of which show the hand of the right person and side
  long hands_detectable = 0; ///< detectable true hands of tracked people, per view and frame
  long faces_retained = 0, faces_correct = 0, faces_detectable = 0;
  double hand_mm = 0.0;      ///< mean 3D error of both hands' 21 keypoints after fitting
  double face_mm = 0.0;      ///< mean 3D error of the 68 face landmarks after fitting
  double own_ms_median = 0.0;  ///< per view: RoIs + scores + NMS, networks excluded
  double own_ms_p90 = 0.0;
  double HandAccuracy() const { return hands_retained ? double(hands_correct) / hands_retained : 0.0; }
  double HandRecall() const { return hands_detectable ? double(hands_correct) / hands_detectable : 0.0; }
  double FaceAccuracy() const { return faces_retained ? double(faces_correct) / faces_retained : 0.0; }
  double FaceRecall() const { return faces_detectable ? double(faces_correct) / faces_detectable : 0.0; }
};

/// @throws std::invalid_argument for invalid options.
HandBootstrapResult RunHandBootstrap(const BodyModel& model, const HandBootstrapRun& run);

/// Arguments of `tcap bench hands`.
struct BenchHandsArgs {
  std::string scenario = "all";  ///< "all" = every hard scenario, or one name
  uint64_t seed = 1;
  int frames = 100;
};

/// Prints bootstrapping (synchronous and pipelined) vs the per-wrist baseline. Returns the exit code.
int RunBenchHands(const BenchHandsArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench hands` under the `bench` subcommand (command.h).
void AddBenchHandsCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
