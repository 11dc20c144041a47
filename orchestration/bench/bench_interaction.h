#pragma once
/// @file `tcap bench interaction`: the feedback ablation (Zhang et al., ICCV 2021, Section
/// 6, Fig. 10) on synthetic close interaction: 4D association of the same detections with
/// and without the fitted bodies' visibility masks weighing the tracking edges (Eq. 6).

#include <ostream>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "synthetic/total_world.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// What one association run scored against the truth.
struct InteractionScore {
  long person_frames = 0;     ///< true people matched to a track, after warm-up
  long missed = 0;            ///< true people without a track
  int identity_switches = 0;  ///< a true person's track id changed
  long extra_tracks = 0;      ///< tracks matched to no true person (a duplicate, a phantom), per frame
  double joint_mm = 0.0;      ///< mean error of the tracked BODY_25 joints
  /// Limbs (BODY_25 kinematic bones) whose mean endpoint error exceeds half their length:
  /// the PCP criterion, as a rate of all scored limbs.
  double wrong_limb_rate = 0.0;
  double feedback_ms = 0.0;   ///< mean fit + masks per frame (with feedback)

  /// The error count of CLEAR MOT's accuracy (Bernardin and Stiefelhagen, 2008): misses,
  /// false positives and identity switches. A duplicate track kept all along costs every
  /// frame; ending it costs the one switch of the people it was matched to.
  long TrackingErrors() const { return missed + extra_tracks + identity_switches; }
};

/// Association over `world` with or without feedback (body-only fit of every tracked
/// person, masks of every view attached to the next frame).
InteractionScore RunInteraction(const BodyModel& model, const TotalWorldOptions& world, bool feedback,
                                int warmup_frames = 5);

/// The body detector of the ablation: what a real detector does in close interaction
/// (limb fields leaking across people up to 120 px apart, 5 px noise, 10 % misses, 0.1
/// false positives per joint and view). With the default synthetic detector association
/// alone is already right on these scenes and there is nothing for feedback to fix.
DetectorErrorModel CloseInteractionDetector();

/// The ablation's scenes (Section 6): hugging, passing behind each other (interaction,
/// crowd), handshakes, crossed arms.
std::vector<std::string> InteractionAblationScenarios();

/// One ablation row: a scenario at a camera count, with and without feedback.
struct InteractionAblationRow {
  std::string scenario;
  int views = 0;
  InteractionScore off, on;
};

/// Runs every scenario at every camera count with and without feedback.
std::vector<InteractionAblationRow> RunInteractionAblation(const BodyModel& model,
                                                           const std::vector<std::string>& scenarios,
                                                           const std::vector<int>& views, int frames, uint64_t seed,
                                                           const DetectorErrorModel& detector);

/// Arguments of `tcap bench interaction`.
struct BenchInteractionArgs {
  std::string scenario = "all";  ///< all = InteractionAblationScenarios()
  uint64_t seed = 1;
  int frames = 100;
  std::vector<int> views = {6, 8};
  DetectorErrorModel detector = CloseInteractionDetector();
};

/// Prints the ablation table. Returns the exit code.
int RunBenchInteraction(const BenchInteractionArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench interaction` under the `bench` subcommand (command.h).
void AddBenchInteractionCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
