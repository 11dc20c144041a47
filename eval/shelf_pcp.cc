#include "eval/shelf_pcp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "eval/hungarian.h"
#include "fusion/quality/sample_statistics.h"

namespace tcap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per-actor accumulators while walking the frames.
struct ActorAccum {
  std::array<std::array<int, kShelfLimbCount>, kPcpRuleCount> correct{};
  int matched = 0, annotated = 0;
  std::vector<std::pair<int, int>> ids;
  std::array<std::vector<double>, 15> errors;
};

// The frames to score: the requested range clipped to what both inputs have, with notes.
std::pair<int, int> ScoredRange(int gt_frames, int pred_frames, const ShelfEvalOptions& o, std::vector<std::string>* notes) {
  const int first = std::max(0, o.first_frame);
  int last = o.last_frame < 0 ? gt_frames - 1 : o.last_frame;
  if (last > gt_frames - 1) {
    if (notes) notes->push_back("requested last frame " + std::to_string(last) + " but the GT has only " +
                                std::to_string(gt_frames) + " frames; scoring up to frame " + std::to_string(gt_frames - 1));
    last = gt_frames - 1;
  }
  if (last > pred_frames - 1) {
    if (notes) notes->push_back("the predictions end at frame " + std::to_string(pred_frames - 1) + " but the GT range ends at " +
                                std::to_string(last) + "; scoring the overlap only");
    last = pred_frames - 1;
  }
  return {first, last};
}

std::vector<Shelf15Pose> ConvertFrame(const std::vector<Skeleton3D>& skeletons, const ShelfEvalOptions& o) {
  std::vector<Shelf15Pose> out;
  out.reserve(skeletons.size());
  for (const Skeleton3D& s : skeletons) out.push_back(Body25ToShelf15(s, o.head, o.head_model, o.joint_offsets));
  return out;
}

double Rate(int correct, int count) { return count > 0 ? static_cast<double>(correct) / count : kNaN; }

}  // namespace

const std::array<std::pair<int, int>, kShelfLimbCount>& ShelfPcpLimbs() {
  static const std::array<std::pair<int, int>, kShelfLimbCount> limbs = {
      {{9, 10}, {8, 7}, {10, 11}, {7, 6}, {3, 4}, {2, 1}, {4, 5}, {1, 0}, {12, 13}, {12, 14}}};
  return limbs;
}

const std::array<const char*, kShelfLimbCount>& ShelfPcpLimbNames() {
  static const std::array<const char*, kShelfLimbCount> names = {"LUA", "RUA", "LLA", "RLA", "LUL",
                                                                 "RUL", "LLL", "RLL", "Head", "Torso"};
  return names;
}

const char* PcpRuleName(PcpRule rule) {
  switch (rule) {
    case PcpRule::kLenient: return "lenient";
    case PcpRule::kStrict: return "strict";
    case PcpRule::kMissedCounts: return "missed_counts";
  }
  return "?";
}

bool ShelfLimbCorrect(const Shelf15Pose& pred, const Shelf15Pose& gt, int limb, bool strict) {
  const auto [a, b] = ShelfPcpLimbs().at(limb);
  const double length = (gt.col(a) - gt.col(b)).norm();
  const double ea = (pred.col(a) - gt.col(a)).norm(), eb = (pred.col(b) - gt.col(b)).norm();
  if (strict) return ea < 0.5 * length && eb < 0.5 * length;
  return ea + eb < length;  // mean endpoint error < alpha * length with alpha = 0.5
}

std::vector<int> MatchShelfFrame(const std::vector<Shelf15Pose>& pred, const std::vector<ShelfPerson>& gt) {
  Eigen::MatrixXd cost(gt.size(), pred.size());
  for (size_t g = 0; g < gt.size(); ++g)
    for (size_t p = 0; p < pred.size(); ++p) cost(g, p) = (pred[p] - gt[g].joints).colwise().norm().sum();
  return SolveAssignment(cost);
}

namespace {

/// Scores frame f: matches its predictions to the GT people and adds every GT person's
/// limbs, identity and joint errors to its actor's accumulator.
void AccumulateFrame(int f, const ShelfGroundTruth& gt, const std::vector<std::vector<Skeleton3D>>& pred,
                     const ShelfEvalOptions& options, std::map<int, ActorAccum>* acc) {
  const std::vector<Shelf15Pose> poses = ConvertFrame(pred[f], options);
  const std::vector<int> match = MatchShelfFrame(poses, gt[f]);
  for (size_t g = 0; g < gt[f].size(); ++g) {
    ActorAccum& a = (*acc)[gt[f][g].id];
    ++a.annotated;
    if (match[g] < 0) continue;  // unmatched: skipped by kLenient/kStrict, all wrong in kMissedCounts
    ++a.matched;
    const Shelf15Pose& p = poses[match[g]];
    const Shelf15Pose& t = gt[f][g].joints;
    for (int l = 0; l < kShelfLimbCount; ++l) {
      const bool lenient = ShelfLimbCorrect(p, t, l, false);
      a.correct[static_cast<int>(PcpRule::kLenient)][l] += lenient;
      a.correct[static_cast<int>(PcpRule::kMissedCounts)][l] += lenient;
      a.correct[static_cast<int>(PcpRule::kStrict)][l] += ShelfLimbCorrect(p, t, l, true);
    }
    a.ids.emplace_back(f, pred[f][match[g]].id);
    for (int j = 0; j < 15; ++j) a.errors[j].push_back((p.col(j) - t.col(j)).norm());
  }
}

/// The PCP table of rule r: a row per actor, and the mean over A1-A3 of those with scored
/// frames (the others listed as left out).
PcpTable ScorePcpTable(int r, const std::map<int, ActorAccum>& acc) {
  PcpTable table;
  table.rule = static_cast<PcpRule>(r);
  double sum = 0;
  int used = 0;
  for (const auto& [id, a] : acc) {
    ActorPcp row;
    row.actor_id = id;
    row.count = table.rule == PcpRule::kMissedCounts ? a.annotated : a.matched;
    row.correct = a.correct[r];
    double avg = 0;
    for (int l = 0; l < kShelfLimbCount; ++l) avg += row.rate[l] = Rate(row.correct[l], row.count);
    row.average = row.count > 0 ? avg / kShelfLimbCount : kNaN;
    if (id >= 0 && id <= 2 && row.count > 0) sum += row.average, ++used;
    table.actors.push_back(row);
  }
  for (int id = 0; id <= 2; ++id) {
    const auto it = acc.find(id);
    const int count = it == acc.end() ? 0 : (table.rule == PcpRule::kMissedCounts ? it->second.annotated : it->second.matched);
    if (count == 0) table.a123_left_out.push_back(id);
  }
  table.a123_mean = used > 0 ? sum / used : kNaN;
  return table;
}

/// Actor `id`'s identity switches and median joint errors; takes its ids and errors.
ActorDiagnostics Diagnose(int id, ActorAccum* a) {
  ActorDiagnostics d;
  d.actor_id = id;
  d.gt_frames = a->annotated;
  d.matched_frames = a->matched;
  d.matched_ids = std::move(a->ids);
  for (size_t k = 1; k < d.matched_ids.size(); ++k) d.id_switches += d.matched_ids[k].second != d.matched_ids[k - 1].second;
  for (int j = 0; j < 15; ++j) d.median_joint_error[j] = Median(std::move(a->errors[j]));
  return d;
}

}  // namespace

ShelfReport EvaluateShelf(const ShelfGroundTruth& gt, const std::vector<std::vector<Skeleton3D>>& pred,
                          const ShelfEvalOptions& options) {
  ShelfReport report;
  report.head = options.head;
  report.head_model = options.head_model;
  const auto [first, last] =
      ScoredRange(static_cast<int>(gt.size()), static_cast<int>(pred.size()), options, &report.notes);
  report.first_frame = first;
  report.last_frame = last;
  report.frames_scored = std::max(0, last - first + 1);

  std::map<int, ActorAccum> acc;
  for (int f = first; f <= last; ++f) AccumulateFrame(f, gt, pred, options, &acc);
  for (int r = 0; r < kPcpRuleCount; ++r) report.tables[r] = ScorePcpTable(r, acc);
  for (int id : report.tables[0].a123_left_out)
    report.notes.push_back("actor " + std::to_string(id) + " (A" + std::to_string(id + 1) +
                           ") has no matched frame and is left out of the A1-A3 mean");
  for (auto& [id, a] : acc) {
    report.actors.push_back(Diagnose(id, &a));
    report.total_id_switches += report.actors.back().id_switches;
  }
  return report;
}

std::vector<std::pair<Skeleton3D, ShelfPerson>> CollectShelfMatches(const ShelfGroundTruth& gt,
                                                                    const std::vector<std::vector<Skeleton3D>>& pred,
                                                                    const ShelfEvalOptions& options) {
  std::vector<std::pair<Skeleton3D, ShelfPerson>> out;
  const auto [first, last] = ScoredRange(static_cast<int>(gt.size()), static_cast<int>(pred.size()), options, nullptr);
  for (int f = first; f <= last; ++f) {
    const std::vector<int> match = MatchShelfFrame(ConvertFrame(pred[f], options), gt[f]);
    for (size_t g = 0; g < gt[f].size(); ++g)
      if (match[g] >= 0) out.emplace_back(pred[f][match[g]], gt[f][g]);
  }
  return out;
}

HeadModelFit FitHeadModelDetailed(const std::vector<std::pair<Skeleton3D, ShelfPerson>>& matched) {
  std::vector<std::pair<Skeleton3D, Shelf15Pose>> poses;
  poses.reserve(matched.size());
  for (const auto& [s, g] : matched) poses.emplace_back(s, g.joints);
  return FitHeadModelToPoses(poses);
}

HeadModel FitHeadModel(const std::vector<std::pair<Skeleton3D, ShelfPerson>>& matched) {
  return FitHeadModelDetailed(matched).model;
}

}  // namespace tcap
