#pragma once
/// @file Shelf PCP evaluation exactly as the reference evaluator computes it (FORMAT.md 7),
/// plus stricter variants and identity / per-joint diagnostics.

#include <array>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "eval/shelf_gt_io.h"
#include "eval/shelf_convert.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Number of PCP limbs (FORMAT.md 7).
inline constexpr int kShelfLimbCount = 10;

/// The 10 PCP limbs as SHELF15 index pairs, in the evaluator's order (FORMAT.md 7):
/// LUA 9-10, RUA 8-7, LLA 10-11, RLA 7-6, LUL 3-4, RUL 2-1, LLL 4-5, RLL 1-0, Head 12-13,
/// Torso 12-14.
const std::array<std::pair<int, int>, kShelfLimbCount>& ShelfPcpLimbs();
/// Short limb names: "LUA", "RUA", "LLA", "RLA", "LUL", "RUL", "LLL", "RLL", "Head", "Torso".
const std::array<const char*, kShelfLimbCount>& ShelfPcpLimbNames();

/// The scoring variants.
enum class PcpRule {
  /// The reference rule (FORMAT.md 7): |p_a-g_a| + |p_b-g_b| < |g_a-g_b|, i.e. the mean
  /// endpoint error is below 0.5 limb lengths. Unmatched GT persons are skipped.
  kLenient,
  /// Both endpoint errors below 0.5 limb lengths. Unmatched GT persons are skipped.
  kStrict,
  /// The lenient limb rule, but an unmatched GT person counts as 10 wrong limbs (it enters
  /// the denominator), so missing a person is no longer free.
  kMissedCounts,
};
inline constexpr int kPcpRuleCount = 3;
/// "lenient", "strict", "missed_counts".
const char* PcpRuleName(PcpRule rule);

/// Whether limb `limb` (0..9) of a prediction is correct against GT under the lenient
/// (strict = false) or strict rule (FORMAT.md 7).
bool ShelfLimbCorrect(const Shelf15Pose& pred, const Shelf15Pose& gt, int limb, bool strict);

/// Matches one frame (FORMAT.md 7): cost(p, g) = sum over the 15 joints of the 3D distance,
/// minimum-cost assignment, no distance gate. @returns per GT person the matched prediction
/// index, or -1 (only when there are fewer predictions than GT persons).
std::vector<int> MatchShelfFrame(const std::vector<Shelf15Pose>& pred, const std::vector<ShelfPerson>& gt);

/// What to score and how.
struct ShelfEvalOptions {
  int first_frame = 0;
  int last_frame = -1;  ///< inclusive; -1 = the last GT frame
  HeadModelKind head = HeadModelKind::kHeadFrame;
  HeadModel head_model;
  ShelfJointOffsets joint_offsets;
};

/// One GT actor's row of one PCP table.
struct ActorPcp {
  int actor_id = -1;
  int count = 0;  ///< denominator: matched frames (plus unmatched ones for kMissedCounts)
  std::array<int, kShelfLimbCount> correct{};
  std::array<double, kShelfLimbCount> rate{};  ///< NaN when count == 0
  double average = 0.0;                        ///< mean of the 10 rates; NaN when count == 0
};

/// One PCP table: every GT actor of the scored frames, ascending id.
struct PcpTable {
  PcpRule rule = PcpRule::kLenient;
  std::vector<ActorPcp> actors;
  /// Mean of `average` over actor ids 0, 1, 2 (the paper's A1-A3) that have count > 0;
  /// NaN if none has. `a123_left_out` lists the ids among 0-2 that were left out.
  double a123_mean = 0.0;
  std::vector<int> a123_left_out;
};

/// Identity and accuracy diagnostics of one GT actor.
struct ActorDiagnostics {
  int actor_id = -1;
  int gt_frames = 0;       ///< scored frames in which the actor is annotated
  int matched_frames = 0;  ///< of those, frames with a matched prediction
  /// (frame, prediction id) for every matched frame, in frame order.
  std::vector<std::pair<int, int>> matched_ids;
  /// Number of changes of the matched prediction id between consecutive matched frames.
  int id_switches = 0;
  /// Median 3D error (m) of each SHELF15 joint over the matched frames; NaN if none.
  std::array<double, 15> median_joint_error{};
};

/// Everything EvaluateShelf measures.
struct ShelfReport {
  int first_frame = 0, last_frame = -1;  ///< the frames actually scored (inclusive)
  int frames_scored = 0;
  HeadModelKind head = HeadModelKind::kHeadFrame;
  HeadModel head_model;
  std::array<PcpTable, kPcpRuleCount> tables;  ///< indexed by PcpRule
  std::vector<ActorDiagnostics> actors;        ///< ascending actor id
  int total_id_switches = 0;
  /// Human-readable remarks: clipped frame ranges, actors left out of the A1-A3 mean.
  std::vector<std::string> notes;
};

/// Scores frames [first_frame, last_frame] clipped to the frames both `gt` and `pred` have;
/// a clip is recorded in `notes`. Predictions are BODY_25 skeletons (FORMAT.md 7 conversion
/// with the chosen head model). @throws std::invalid_argument on a skeleton with < 19 joints.
ShelfReport EvaluateShelf(const ShelfGroundTruth& gt, const std::vector<std::vector<Skeleton3D>>& pred,
                          const ShelfEvalOptions& options);

/// The (prediction, GT) pairs matched in the frames EvaluateShelf would score, for
/// FitHeadModel. Matching uses options.head / options.head_model for the head joints.
std::vector<std::pair<Skeleton3D, ShelfPerson>> CollectShelfMatches(const ShelfGroundTruth& gt,
                                                                    const std::vector<std::vector<Skeleton3D>>& pred,
                                                                    const ShelfEvalOptions& options);

/// Calibrates the kHeadFrame coefficients on matched pairs (see FitHeadModelToPoses): fits
/// GT Shelf 12 and 13 by least squares for each default blend weight and keeps the best.
/// @throws std::invalid_argument if no pair has usable head joints.
HeadModel FitHeadModel(const std::vector<std::pair<Skeleton3D, ShelfPerson>>& matched);
/// As FitHeadModel, with sample count and residuals.
HeadModelFit FitHeadModelDetailed(const std::vector<std::pair<Skeleton3D, ShelfPerson>>& matched);

/// Prints one table per rule (actor rows, limb columns), the A1-A3 means, identity switches
/// and per-joint median errors.
void PrintShelfReport(const ShelfReport& report, std::ostream& out);
/// The report as JSON (NaN written as null) for scripts.
std::string ShelfReportToJson(const ShelfReport& report);

}  // namespace tcap
