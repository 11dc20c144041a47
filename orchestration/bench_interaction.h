#pragma once
/// @file `tcap bench interaction`: the feedback ablation (Zhang et al., ICCV 2021, Section
/// 6, Fig. 10) on synthetic close interaction: 4D association of the same detections with
/// and without the fitted bodies' visibility masks weighing the tracking edges (Eq. 6).

#include <ostream>
#include <string>

#include "common/body_model/body_model.h"
#include "common/synthetic/total_world.h"

namespace tcap {

/// What one association run scored against the truth.
struct InteractionScore {
  long person_frames = 0;     ///< true people matched to a track, after warm-up
  long missed = 0;            ///< true people without a track
  int identity_switches = 0;  ///< a true person's track id changed
  double joint_mm = 0.0;      ///< mean error of the tracked BODY_25 joints
  /// Limbs (BODY_25 kinematic bones) whose mean endpoint error exceeds half their length:
  /// the PCP criterion, as a rate of all scored limbs.
  double wrong_limb_rate = 0.0;
  double feedback_ms = 0.0;   ///< mean fit + masks per frame (with feedback)
};

/// Association over `world` with or without feedback (body-only fit of every tracked
/// person, masks of every view attached to the next frame).
InteractionScore RunInteraction(const BodyModel& model, const TotalWorldOptions& world, bool feedback,
                                int warmup_frames = 5);

/// Arguments of `tcap bench interaction`.
struct BenchInteractionArgs {
  std::string scenario = "all";
  uint64_t seed = 1;
  int frames = 150;
};

/// Prints the ablation table. Returns the exit code.
int RunBenchInteraction(const BenchInteractionArgs& args, std::ostream& out, std::ostream& err);

}  // namespace tcap
