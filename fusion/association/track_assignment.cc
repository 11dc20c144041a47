#include "fusion/association/track_assignment.h"

#include <algorithm>

namespace tcap {
namespace {

struct Scored {
  double score;
  int person;
  int candidate;
};

// The tracking edge z_t of a person's predicted joint to a candidate's ray.
double TrackingEdge(const Eigen::Vector3d& joint, const CandidateNode& node, double track_distance) {
  return std::max(0.0, 1.0 - PointRayDistance(joint, node.ray) / track_distance);
}

// Index of each person among the view's mask ids (-1: the masks do not know them).
std::vector<int> TauIndices(const CandidateGraph& graph, int view, const std::vector<PersonPrediction>& people) {
  const std::vector<int>& ids = graph.TauPersonIds(view);
  std::vector<int> index(people.size(), -1);
  for (size_t k = 0; k < people.size(); ++k) {
    const auto it = std::find(ids.begin(), ids.end(), people[k].id);
    if (it != ids.end()) index[k] = static_cast<int>(it - ids.begin());
  }
  return index;
}

// tau of the person at `index` of the view's mask ids, or -1 where the candidate carries
// none for them (no masks, a person the masks do not know).
double TauAt(const CandidateNode& node, int index) {
  if (index < 0 || !node.tau || static_cast<size_t>(index) >= node.tau->size()) return -1.0;
  return (*node.tau)[index];
}

// Joint j's tracking terms in one view, each tracking edge computed once: edge[k * n + c]
// (0 where person k does not predict the joint) and, with masks, each candidate's Eq. 6
// denominator sum_i tau_i w_i over the tracked people the masks know, w_i the person's
// tracking edge to the candidate (1 for a person who lost this joint: it could be any).
struct TrackingTerms {
  std::vector<double> edge;
  std::vector<double> contest;  ///< empty without masks
};

void ScoreTrackingEdges(const std::vector<CandidateNode>& candidates, int j, const std::vector<PersonPrediction>& people,
                        const std::vector<int>& tau_index, bool masks, double track_distance, TrackingTerms* out) {
  const size_t n = candidates.size();
  out->edge.assign(people.size() * n, 0.0);
  out->contest.assign(masks ? n : 0, 0.0);
  for (size_t k = 0; k < people.size(); ++k) {
    const bool known = people[k].known[j];
    for (size_t c = 0; c < n; ++c) {
      const double z = known ? TrackingEdge(people[k].joints.col(j), candidates[c], track_distance) : 0.0;
      out->edge[k * n + c] = z;
      const double tau = masks ? TauAt(candidates[c], tau_index[k]) : -1.0;
      if (tau > 0) out->contest[c] += tau * (known ? z : 1.0);
    }
  }
}

// Eq. 6's factor for person k with tau `own` and tracking edge z: tau_k / (tau_k +
// sum_{i != k} tau_i w_i), the masks arbitrating between the people whose joint could be
// this candidate (Zhang et al. divide by every person's tau; a wrist seen against its
// partner's body then lost most of its tracking edge to a partner whose own wrist was
// nowhere near: a hug, a hand on a shoulder). 1 where the masks do not know the person
// or reach no contender.
double OccupancyShare(double own, double z, double contest) {
  if (own < 0) return 1.0;
  const double others = std::max(0.0, contest - own * z);
  return own + others > 0 ? own / (own + others) : 1.0;
}

}  // namespace

std::vector<ViewAssignment> AssignToTrackedPeople(const CandidateGraph& graph, const LimbGraph& limbs,
                                                  const std::vector<PersonPrediction>& people,
                                                  const AssociationOptions& options) {
  const int joint_count = static_cast<int>(limbs.limbs_of_joint.size());
  std::vector<ViewAssignment> result(graph.view_count(),
                                     ViewAssignment(people.size(), std::vector<int>(joint_count, -1)));
  std::vector<Scored> scored;
  TrackingTerms terms;          // of the joint being assigned (first sweep)
  std::vector<int> tau_index;   // per person, in the view being assigned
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
    // The second sweep scores only people without a prediction of j: no tracking term.
    if (!only_lost)
      ScoreTrackingEdges(candidates, j, people, tau_index, options.use_occupancy && !graph.TauPersonIds(v).empty(),
                         options.track_distance, &terms);
    for (size_t k = 0; k < people.size(); ++k) {
      const PersonPrediction& person = people[k];
      if (assignment[k][j] >= 0 || (only_lost && person.known[j])) continue;
      for (size_t c = 0; c < candidates.size(); ++c) {
        if (taken[j][c]) continue;
        double sum = 0, weight = 0;
        if (person.known[j]) {
          const double z = terms.edge[k * candidates.size() + c];
          const double share =
              terms.contest.empty() ? 1.0 : OccupancyShare(TauAt(candidates[c], tau_index[k]), z, terms.contest[c]);
          sum += options.track_weight * share * z;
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
    tau_index = TauIndices(graph, v, people);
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
