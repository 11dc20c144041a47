#include "fusion/association/bone_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace tcap {
namespace {

/// How far the bone from `parent` to `joint` is from `expected` (metres).
double BoneDeviation(const TriangulatedSkeleton& s, int joint, const Eigen::Vector3d& parent, double expected) {
  return std::abs((s.position.col(joint) - parent).norm() - expected);
}

/// Re-triangulates `joint` leaving out each of its views in turn; the result whose bone
/// deviates least (and within `tolerance`) replaces *observed. False when none does.
bool RepairByDroppingAView(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                           const std::vector<std::vector<int>>& choice, int joint, const Eigen::Vector3d& parent,
                           double expected, double tolerance, const AssociationOptions& options,
                           TriangulatedSkeleton* observed) {
  const int views = graph.view_count();
  std::vector<bool> used(views);
  for (int v = 0; v < views; ++v) used[v] = observed->inlier[v][joint];
  TriangulatedSkeleton best;
  double best_deviation = std::numeric_limits<double>::infinity();
  for (int drop = 0; drop < views; ++drop) {
    if (!used[drop]) continue;
    std::vector<bool> use = used;
    use[drop] = false;
    TriangulatedSkeleton trial = *observed;
    TriangulateJoint(cameras, graph, choice, joint, use, options.triangulation, &trial);
    if (!trial.valid[joint]) continue;
    const double d = BoneDeviation(trial, joint, parent, expected);
    if (d <= tolerance && d < best_deviation) best = std::move(trial), best_deviation = d;
  }
  if (!std::isfinite(best_deviation)) return false;
  *observed = std::move(best);
  return true;
}

/// Where `joint` is this frame: its estimate, else the track's; none when neither knows it.
std::optional<Eigen::Vector3d> KnownPosition(int joint, const PersonTrack& track,
                                             const TriangulatedSkeleton& observed) {
  if (observed.valid[joint]) return observed.position.col(joint);
  if (track.Knows(joint)) return track.Position(joint);
  return std::nullopt;
}

/// The nearest known ancestor of `joint`, whose parent is unknown, and how far from it
/// `joint` can lie: the bones between them end to end, each at its learnt length plus
/// BoneTolerance, or max_limb_length while unlearnt. None when no ancestor is known.
struct AncestorReach {
  Eigen::Vector3d position;
  double reach = 0;
};
std::optional<AncestorReach> NearestKnownAncestor(int joint, const std::vector<int>& parents,
                                                  const PersonTrack& track, const TriangulatedSkeleton& observed,
                                                  const AssociationOptions& options) {
  const auto bone_reach = [&](int j) {
    const std::optional<double> learnt = track.bones().Expected(j);
    return learnt ? *learnt + BoneTolerance(*learnt, options) : options.max_limb_length;
  };
  double reach = bone_reach(joint);
  for (int j = parents[joint]; parents[j] >= 0; j = parents[j]) {
    reach += bone_reach(j);
    if (const std::optional<Eigen::Vector3d> x = KnownPosition(parents[j], track, observed))
      return AncestorReach{*x, reach};
  }
  return std::nullopt;
}

/// A joint whose parent is unknown may still lie no further from its nearest known ancestor
/// than the bones between them reach (two views' rays also meet far from the person); one
/// that does is repaired by dropping a view, else dropped.
void CheckAgainstAncestor(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                          const std::vector<std::vector<int>>& choice, int joint, const std::vector<int>& parents,
                          const PersonTrack& track, const AssociationOptions& options,
                          TriangulatedSkeleton* observed) {
  const std::optional<AncestorReach> ancestor = NearestKnownAncestor(joint, parents, track, *observed, options);
  if (!ancestor || BoneDeviation(*observed, joint, ancestor->position, 0.0) <= ancestor->reach) return;
  if (RepairByDroppingAView(cameras, graph, choice, joint, ancestor->position, 0.0, ancestor->reach, options,
                            observed))
    return;
  DropJoint(joint, observed);
}

}  // namespace

double BoneTolerance(double length, const AssociationOptions& options) {
  return std::max(options.bone_tolerance_min, options.bone_tolerance_fraction * length);
}

bool ContradictsBody(const PersonTrack& track, const TriangulatedSkeleton& skeleton, const std::vector<int>& parents,
                     const AssociationOptions& options) {
  int contradicted = 0;
  double compared_length = 0, contradicted_length = 0;
  for (size_t j = 0; j < parents.size(); ++j) {
    const int p = parents[j];
    if (p < 0 || !MultiViewBone(skeleton, static_cast<int>(j), p)) continue;
    const std::optional<double> learnt = track.bones().Expected(static_cast<int>(j));
    if (!learnt) continue;
    compared_length += *learnt;
    const double length = (skeleton.position.col(j) - skeleton.position.col(p)).norm();
    if (std::abs(length - *learnt) <= BoneTolerance(*learnt, options)) continue;
    ++contradicted;
    contradicted_length += *learnt;
  }
  return contradicted >= 2 && 2 * contradicted_length > compared_length;
}

void EnforceBoneLengths(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                        const std::vector<std::vector<int>>& choice, const std::vector<int>& kinematic_order,
                        const std::vector<int>& parents, PersonTrack* track, const AssociationOptions& options,
                        TriangulatedSkeleton* observed) {
  for (int j : kinematic_order) {
    const int p = parents[j];
    if (p < 0 || !observed->valid[j]) continue;
    const std::optional<Eigen::Vector3d> known_parent = KnownPosition(p, *track, *observed);
    if (!known_parent) {
      CheckAgainstAncestor(cameras, graph, choice, j, parents, *track, options, observed);
      continue;
    }
    const Eigen::Vector3d parent = *known_parent;
    // Before the person's own length is learnt, only the longest plausible limb bounds it.
    const std::optional<double> learnt = track->bones().Expected(j);
    const double expected = learnt ? *learnt : 0.0;
    const double tolerance = learnt ? BoneTolerance(expected, options) : options.max_limb_length;
    if (BoneDeviation(*observed, j, parent, expected) <= tolerance) continue;
    if (RepairByDroppingAView(cameras, graph, choice, j, parent, expected, tolerance, options, observed)) continue;
    if (learnt && MultiViewBone(*observed, j, p) &&
        track->ContradictBone(j, (observed->position.col(j) - parent).norm(), tolerance))
      continue;
    DropJoint(j, observed);
  }
}

}  // namespace tcap
