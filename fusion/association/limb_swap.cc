#include "fusion/association/limb_swap.h"

#include <algorithm>

namespace tcap {
namespace {

// The end of joint j's PAF limb to `parent`, or nullptr where the layout has no such limb.
const LimbEnd* LimbToParent(const LimbGraph& limbs, int j, int parent) {
  for (const LimbEnd& end : limbs.limbs_of_joint[j])
    if (end.other_joint == parent) return &end;
  return nullptr;
}

// Views where exchanging a's and b's joint j gains more than `margin` of PAF, or 0 when any
// view loses more than that (two people apart lose in their first common view).
int ViewsForExchange(const CandidateGraph& graph, const LimbEnd& end, int j, int parent, size_t a, size_t b,
                     const std::vector<ViewAssignment>& assignment, double margin) {
  int gains = 0;
  for (int v = 0; v < graph.view_count(); ++v) {
    const std::vector<int>& pa = assignment[v][a];
    const std::vector<int>& pb = assignment[v][b];
    if (pa[j] < 0 || pb[j] < 0 || pa[parent] < 0 || pb[parent] < 0) continue;
    const double kept = graph.PafFrom(v, end, pa[j], pa[parent]) + graph.PafFrom(v, end, pb[j], pb[parent]);
    const double exchanged = graph.PafFrom(v, end, pb[j], pa[parent]) + graph.PafFrom(v, end, pa[j], pb[parent]);
    if (kept - exchanged > margin) return 0;
    gains += exchanged - kept > margin;
  }
  return gains;
}

// Joint j and every joint below it in the kinematic tree.
std::vector<bool> Subtree(const std::vector<int>& parents, const std::vector<int>& kinematic_order, int j) {
  std::vector<bool> below(parents.size(), false);
  below[j] = true;
  for (int k : kinematic_order)
    if (parents[k] >= 0 && below[parents[k]]) below[k] = true;
  return below;
}

}  // namespace

int SwapCrossedLimbs(const CandidateGraph& graph, const LimbGraph& limbs, const std::vector<int>& parents,
                     const std::vector<int>& kinematic_order, const AssociationOptions& options,
                     std::vector<ViewAssignment>* assignment) {
  if (assignment->empty()) return 0;
  const size_t people = (*assignment)[0].size();
  int swaps = 0;
  for (int j : kinematic_order) {
    const int parent = parents[j];
    if (parent < 0) continue;
    const LimbEnd* end = LimbToParent(limbs, j, parent);
    if (!end) continue;
    for (size_t a = 0; a < people; ++a) {
      for (size_t b = a + 1; b < people; ++b) {
        if (ViewsForExchange(graph, *end, j, parent, a, b, *assignment, options.min_swap_paf_gain) <
            options.min_swap_views)
          continue;
        const std::vector<bool> below = Subtree(parents, kinematic_order, j);
        for (ViewAssignment& view : *assignment)
          for (size_t k = 0; k < below.size(); ++k)
            if (below[k]) std::swap(view[a][k], view[b][k]);
        ++swaps;
      }
    }
  }
  return swaps;
}

}  // namespace tcap
