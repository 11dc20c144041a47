#include "fusion/association/track_assignment.h"

#include <algorithm>

namespace tcap {
namespace {

struct Scored {
  double score;
  int person;
  int candidate;
};

// Eq. 6's factor tau_k(c) / sum_i tau_i(c): the share of the candidate's pixel that the
// masks give person `id`. 1 (no change) without priors, for a person the masks do not
// know, or where no mask reaches.
double OccupancyShare(const CandidateGraph& graph, int view, const CandidateNode& node, int id) {
  const std::vector<int>& ids = graph.TauPersonIds(view);
  if (!node.tau || node.tau->empty() || ids.empty()) return 1.0;
  double total = 0.0, own = -1.0;
  for (size_t i = 0; i < ids.size(); ++i) {
    total += (*node.tau)[i];
    if (ids[i] == id) own = (*node.tau)[i];
  }
  if (own < 0 || total <= 0) return 1.0;
  return own / total;
}

}  // namespace

std::vector<ViewAssignment> AssignToTrackedPeople(const CandidateGraph& graph, const LimbGraph& limbs,
                                                  const std::vector<PersonPrediction>& people,
                                                  const AssociationOptions& options) {
  const int joint_count = static_cast<int>(limbs.limbs_of_joint.size());
  std::vector<ViewAssignment> result(graph.view_count(),
                                     ViewAssignment(people.size(), std::vector<int>(joint_count, -1)));
  std::vector<Scored> scored;
  std::vector<std::vector<bool>> taken(joint_count);  // [joint][candidate], this view
  // Scores joint j's untaken candidates for the people still without one (only_lost: and
  // without a prediction of it), then takes the best pairs greedily.
  // Whether the second sweep (below) has anyone to place.
  const bool any_lost = std::any_of(people.begin(), people.end(), [](const PersonPrediction& p) {
    return std::find(p.known.begin(), p.known.end(), false) != p.known.end();
  });
  const auto assign_joint = [&](int v, int j, bool only_lost, ViewAssignment& assignment) {
    const auto& candidates = graph.Candidates(v, j);
    scored.clear();
    for (size_t k = 0; k < people.size(); ++k) {
      const PersonPrediction& person = people[k];
      if (assignment[k][j] >= 0 || (only_lost && person.known[j])) continue;
      for (size_t c = 0; c < candidates.size(); ++c) {
        if (taken[j][c]) continue;
        double sum = 0, weight = 0;
        if (person.known[j]) {
          const double d = PointRayDistance(person.joints.col(j), candidates[c].ray);
          const double occupancy = options.use_occupancy ? OccupancyShare(graph, v, candidates[c], person.id) : 1.0;
          sum += options.track_weight * occupancy * std::max(0.0, 1.0 - d / options.track_distance);
          weight += options.track_weight;
        }
        double paf_sum = 0;
        int paf_count = 0;
        for (const LimbEnd& end : limbs.limbs_of_joint[j]) {
          const int other = assignment[k][end.other_joint];
          if (other < 0) continue;
          paf_sum += graph.PafFrom(v, end, static_cast<int>(c), other);
          ++paf_count;
        }
        if (paf_count > 0) {
          sum += options.paf_weight * paf_sum / paf_count;
          weight += options.paf_weight;
        }
        if (weight <= 0) continue;
        const double score = sum / weight;
        if (score >= options.min_assignment_score) scored.push_back({score, static_cast<int>(k), static_cast<int>(c)});
      }
    }
    std::sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
    for (const Scored& s : scored) {
      if (taken[j][s.candidate] || assignment[s.person][j] >= 0) continue;
      taken[j][s.candidate] = true;
      assignment[s.person][j] = s.candidate;
    }
  };
  for (int v = 0; v < graph.view_count(); ++v) {
    ViewAssignment& assignment = result[v];
    for (int j = 0; j < joint_count; ++j) taken[j].assign(graph.Candidates(v, j).size(), false);
    for (int j : limbs.order) assign_joint(v, j, false, assignment);
    // Second sweep, extremities first, for joints the prediction lost: with no tracking edge
    // and limb neighbours later in the order (the torso's root) such a joint had nothing to
    // be scored by; now its neighbours' PAFs can place it, so it comes back instead of
    // staying lost while the rest of the person is tracked.
    if (any_lost)
      for (auto it = limbs.order.rbegin(); it != limbs.order.rend(); ++it) assign_joint(v, *it, true, assignment);
  }
  return result;
}

}  // namespace tcap
