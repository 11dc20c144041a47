#include "fusion/association/bone_check.h"

#include <cmath>
#include <limits>

namespace tcap {

void EnforceBoneLengths(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                        const std::vector<std::vector<int>>& choice, const std::vector<int>& kinematic_order,
                        const std::vector<int>& parents, const PersonTrack& track, const AssociationOptions& options,
                        TriangulatedSkeleton* observed) {
  const int views = graph.view_count();
  for (int j : kinematic_order) {
    const int p = parents[j];
    if (p < 0 || !observed->valid[j]) continue;
    Eigen::Vector3d parent;
    if (observed->valid[p]) parent = observed->position.col(p);
    else if (track.Knows(p)) parent = track.Position(p);
    else continue;
    // Before the person's own length is learnt, only the longest plausible limb bounds it.
    const std::optional<double> learnt = track.bones().Expected(j);
    const double expected = learnt ? *learnt : 0.0;
    const double tolerance = learnt ? std::max(options.bone_tolerance_min, options.bone_tolerance_fraction * expected)
                                    : options.max_limb_length;
    auto deviation = [&](const TriangulatedSkeleton& s) {
      return std::abs((s.position.col(j) - parent).norm() - expected);
    };
    if (deviation(*observed) <= tolerance) continue;

    std::vector<bool> used(views);
    for (int v = 0; v < views; ++v) used[v] = observed->inlier[v][j];
    TriangulatedSkeleton best;
    double best_deviation = std::numeric_limits<double>::infinity();
    for (int drop = 0; drop < views; ++drop) {
      if (!used[drop]) continue;
      std::vector<bool> use = used;
      use[drop] = false;
      TriangulatedSkeleton trial = *observed;
      TriangulateJoint(cameras, graph, choice, j, use, options.triangulation, &trial);
      if (!trial.valid[j]) continue;
      const double d = deviation(trial);
      if (d <= tolerance && d < best_deviation) best = std::move(trial), best_deviation = d;
    }
    if (std::isfinite(best_deviation)) {
      *observed = std::move(best);
    } else {
      observed->valid[j] = false;
      observed->quality[j] = 0;
      --observed->valid_count;
    }
  }
}

}  // namespace tcap
