#include "fusion/association/ghost_check.h"

#include <algorithm>
#include <numeric>

namespace tcap {
namespace {

int EvidenceCount(const TriangulatedSkeleton& s) {
  int count = 0;
  for (const std::vector<bool>& view : s.inlier) count += static_cast<int>(std::count(view.begin(), view.end(), true));
  return count;
}

/// True when the ray of `node` (a candidate of `joint`) passes near another person's
/// estimate of that joint: one of the `explainers`.
bool Explained(const CandidateNode& node, int joint, const std::vector<const TriangulatedSkeleton*>& explainers,
               double distance) {
  return std::any_of(explainers.begin(), explainers.end(), [&](const TriangulatedSkeleton* other) {
    return other->valid[joint] && PointRayDistance(other->position.col(joint), node.ray) < distance;
  });
}

/// Person k's candidates (its inliers) that other people explain.
int ExplainedEvidence(const CandidateGraph& graph, const std::vector<ViewAssignment>& assignment, size_t k,
                      const TriangulatedSkeleton& person, const std::vector<const TriangulatedSkeleton*>& explainers,
                      double distance) {
  int explained = 0;
  for (int v = 0; v < graph.view_count(); ++v) {
    for (size_t j = 0; j < person.inlier[v].size(); ++j) {
      if (!person.inlier[v][j]) continue;
      const CandidateNode& node = graph.Candidates(v, static_cast<int>(j))[assignment[v][k][j]];
      explained += Explained(node, static_cast<int>(j), explainers, distance);
    }
  }
  return explained;
}

}  // namespace

std::vector<bool> FindGhosts(const CandidateGraph& graph, const std::vector<ViewAssignment>& assignment,
                             const std::vector<TriangulatedSkeleton>& observed, const std::vector<bool>& considered,
                             const AssociationOptions& options) {
  const size_t n = observed.size();
  std::vector<bool> ghost(n, false);
  std::vector<int> evidence(n);
  for (size_t k = 0; k < n; ++k) evidence[k] = considered[k] ? EvidenceCount(observed[k]) : 0;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return evidence[a] < evidence[b]; });
  for (size_t k : order) {
    if (!considered[k]) continue;
    std::vector<const TriangulatedSkeleton*> explainers;
    for (size_t b = 0; b < n; ++b) {
      if (b == k || !considered[b] || ghost[b]) continue;
      if (!FollowOnePerson(observed[k], observed[b], options.duplicate_track_distance))
        explainers.push_back(&observed[b]);
    }
    const int explained = ExplainedEvidence(graph, assignment, k, observed[k], explainers, options.ghost_ray_distance);
    ghost[k] = explained >= options.min_tracked_joints &&
               explained >= options.ghost_fraction * evidence[k];
  }
  return ghost;
}

}  // namespace tcap
