#pragma once
/// @file `tcap bench total`: the synthetic total-capture world end to end (detections ->
/// 4D association -> two-stage fitting) against its ground truth, with the columns of the
/// paper's Table 2 (Zhang et al., ICCV 2021) and the Fig. 8 ablation of the hand fit.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/body_model/body_model.h"
#include "synthetic/total_world.h"
#include "fusion/fitting/fitting_options.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// How the hands are fitted (the paper's Fig. 8 ablation).
enum class HandFitMode {
  kTwoStage,        ///< regression initialises stage 1, 2D keypoints refine it in stage 2
  kRegressionOnly,  ///< hands from the best view's regression, no 2D hand term
  kKeypointsOnly,   ///< hands from the previous frame (or the mean), 2D hand term only
};
/// "two-stage", "regression", "keypoints".
const char* HandFitModeName(HandFitMode mode);
/// The fitting options of a mode, from `base`.
FittingOptions OptionsFor(HandFitMode mode, FittingOptions base);

/// The summed 3D distance (m) between estimated and true points, and how many were summed.
struct ErrorSum {
  double sum = 0.0;
  long count = 0;
  /// Adds the distance of every column of `estimate` to the same column of `truth`.
  void Add(const Eigen::Matrix3Xd& estimate, const Eigen::Matrix3Xd& truth) {
    for (int k = 0; k < truth.cols(); ++k) sum += (estimate.col(k) - truth.col(k)).norm(), ++count;
  }
  /// The mean in mm; 0 when nothing was added.
  double MeanMm() const { return count > 0 ? 1000.0 * sum / count : 0.0; }
};

/// Mean errors (mm) of one run, and how much was measured.
struct TotalCaptureErrors {
  double body_mm = 0.0;        ///< BODY_25 body joints (all but nose, eyes, ears)
  double head_mm = 0.0;        ///< nose, eyes, ears
  double left_hand_mm = 0.0;   ///< 21 left-hand keypoints
  double right_hand_mm = 0.0;  ///< 21 right-hand keypoints
  double face_mm = 0.0;        ///< 68 face landmarks
  double skeleton_body_mm = 0.0;  ///< the association's skeleton on the same body joints (fitting's input)
  double skeleton_wrist_mm = 0.0; ///< the association's skeleton's wrists
  double skeleton_head_mm = 0.0;  ///< the association's skeleton's nose, eyes and ears
  long person_frames = 0;      ///< fitted people matched to a true person
  long missed_person_frames = 0;  ///< true people with no fitted match
  double stage1_ms_median = 0.0, stage2_ms_median = 0.0;  ///< per person per frame
  double total_ms_median = 0.0;  ///< stage 1 + stage 2 per person per frame
  double total_ms_mean = 0.0;
  double association_ms_median = 0.0;  ///< per frame
  int hand_observations = 0;   ///< hand observations routed to fitted people
  int face_observations = 0;
};

/// One run of the world through association and fitting.
struct TotalCaptureRun {
  TotalWorldOptions world;
  FittingOptions fitting;
  HandFitMode mode = HandFitMode::kTwoStage;
  int warmup_frames = 5;  ///< first frames left out of the errors (tracks forming)
  /// Feed the fitted wrists and head back into the tracks (FourDAssociator::RefineJoints).
  bool refine_extremities = true;
  std::string smpl_out;   ///< when set, writes smpl/000000.json per frame there
  std::string progress;   ///< when set, a progress bar with this label (on a terminal only)
};

/// For each skeleton, the true person of the total world it is (eval/track_matching.h;
/// pelvises within 0.5 m, one to one), or -1.
std::vector<int> MatchTracksToTruth(const std::vector<Skeleton3D>& skeletons, const std::vector<TotalTruth>& truth);

/// Runs it. Fitting runs on `fitting.threads` threads; timings are per person.
/// @throws std::invalid_argument for invalid options.
TotalCaptureErrors RunTotalCapture(const BodyModel& model, const TotalCaptureRun& run);

/// Arguments of `tcap bench total`.
struct BenchTotalArgs {
  std::string scenario = "gestures";
  uint64_t seed = 1;
  int frames = 100;
  std::string mode = "all";  ///< "all" (the three-way ablation) or one HandFitModeName
  int threads = 1;           ///< 1: per-person timings on one core, as the issue asks
  bool refine_extremities = true;  ///< TotalCaptureRun::refine_extremities
  std::string smplx_model;   ///< an official SMPL-X .npz (default: the built-in model)
  std::string out;           ///< write SMPL-X JSON per frame (two-stage run)
};

/// Prints the table. Returns the exit code.
int RunBenchTotal(const BenchTotalArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench total` under the `bench` subcommand (command.h).
void AddBenchTotalCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
