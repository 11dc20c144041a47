#include "fusion/association/person_proposals.h"

#include <algorithm>
#include <numeric>

namespace tcap {
namespace {

struct LimbEdge {
  double paf;
  int joint_a, cand_a, joint_b, cand_b;
};

}  // namespace

std::vector<ParsedPerson> ParseFreeCandidates(const CandidateGraph& graph, const LimbGraph& limbs, int view,
                                              const FreeMask& free, const AssociationOptions& options) {
  const int joint_count = static_cast<int>(limbs.limbs_of_joint.size());
  std::vector<LimbEdge> edges;
  for (int j = 0; j < joint_count; ++j) {
    for (const LimbEnd& end : limbs.limbs_of_joint[j]) {
      if (!end.is_a_side) continue;  // visit each limb once, from its A side
      const int nb = static_cast<int>(graph.Candidates(view, end.other_joint).size());
      const int na = static_cast<int>(graph.Candidates(view, j).size());
      for (int a = 0; a < na; ++a) {
        if (!free[view][j][a]) continue;
        for (int b = 0; b < nb; ++b) {
          if (!free[view][end.other_joint][b]) continue;
          const double paf = graph.Paf(view, end.limb, a, b);
          if (paf >= options.min_paf) edges.push_back({paf, j, a, end.other_joint, b});
        }
      }
    }
  }
  std::sort(edges.begin(), edges.end(), [](const LimbEdge& x, const LimbEdge& y) { return x.paf > y.paf; });

  // group_of[j][c]: index into `groups` of the 2D person holding candidate c of joint j.
  std::vector<std::vector<int>> group_of(joint_count);
  for (int j = 0; j < joint_count; ++j) group_of[j].assign(graph.Candidates(view, j).size(), -1);
  std::vector<std::vector<int>> groups;  // [group][joint] -> candidate
  std::vector<bool> alive;
  for (const LimbEdge& e : edges) {
    int& ga = group_of[e.joint_a][e.cand_a];
    int& gb = group_of[e.joint_b][e.cand_b];
    if (ga < 0 && gb < 0) {
      std::vector<int> g(joint_count, -1);
      g[e.joint_a] = e.cand_a;
      g[e.joint_b] = e.cand_b;
      ga = gb = static_cast<int>(groups.size());
      groups.push_back(std::move(g));
      alive.push_back(true);
    } else if (ga >= 0 && gb < 0) {
      if (groups[ga][e.joint_b] >= 0) continue;
      groups[ga][e.joint_b] = e.cand_b;
      gb = ga;
    } else if (gb >= 0 && ga < 0) {
      if (groups[gb][e.joint_a] >= 0) continue;
      groups[gb][e.joint_a] = e.cand_a;
      ga = gb;
    } else if (ga != gb) {
      std::vector<int>& keep = groups[ga];
      std::vector<int>& drop = groups[gb];
      bool disjoint = true;
      for (int j = 0; j < joint_count && disjoint; ++j) disjoint = keep[j] < 0 || drop[j] < 0;
      if (!disjoint) continue;
      const int dropped = gb;
      for (int j = 0; j < joint_count; ++j) {
        if (drop[j] < 0) continue;
        keep[j] = drop[j];
        group_of[j][drop[j]] = ga;
      }
      alive[dropped] = false;
    }
  }
  std::vector<ParsedPerson> people;
  for (size_t g = 0; g < groups.size(); ++g) {
    if (!alive[g]) continue;
    ParsedPerson p;
    p.view = view;
    p.candidate = groups[g];
    p.joint_count = static_cast<int>(std::count_if(p.candidate.begin(), p.candidate.end(), [](int c) { return c >= 0; }));
    if (p.joint_count >= options.min_parsed_joints) people.push_back(std::move(p));
  }
  return people;
}

namespace {

/// Mean matching score over shared joints; negative when the two share too few joints to
/// be compared.
double MatchScore(const CandidateGraph& graph, const ParsedPerson& a, const ParsedPerson& b,
                  const AssociationOptions& options) {
  double sum = 0;
  int common = 0;
  for (size_t j = 0; j < a.candidate.size(); ++j) {
    if (a.candidate[j] < 0 || b.candidate[j] < 0) continue;
    const double d = RayRayDistance(graph.Candidates(a.view, static_cast<int>(j))[a.candidate[j]].ray,
                                    graph.Candidates(b.view, static_cast<int>(j))[b.candidate[j]].ray);
    sum += std::max(0.0, 1.0 - d / options.match_distance);
    ++common;
  }
  return common >= options.min_common_joints ? sum / common : -1.0;
}

}  // namespace

std::vector<PersonProposal> MatchAcrossViews(const CandidateGraph& graph, const std::vector<ParsedPerson>& parsed,
                                             const AssociationOptions& options) {
  const int n = static_cast<int>(parsed.size());
  Eigen::MatrixXd score = Eigen::MatrixXd::Zero(n, n);
  struct Pair {
    double score;
    int a, b;
  };
  std::vector<Pair> pairs;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (parsed[a].view == parsed[b].view) continue;
      const double s = MatchScore(graph, parsed[a], parsed[b], options);
      score(a, b) = score(b, a) = s;
      if (s >= options.min_match_score) pairs.push_back({s, a, b});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.score > y.score; });

  std::vector<int> cluster_of(n);
  std::iota(cluster_of.begin(), cluster_of.end(), 0);
  std::vector<std::vector<int>> clusters(n);
  for (int i = 0; i < n; ++i) clusters[i] = {i};
  for (const Pair& p : pairs) {
    const int ca = cluster_of[p.a], cb = cluster_of[p.b];
    if (ca == cb) continue;
    bool ok = true;
    for (int x : clusters[ca]) {
      for (int y : clusters[cb]) {
        // Pairs sharing too few joints (score < 0) cannot veto; comparable pairs must match.
        if (parsed[x].view == parsed[y].view || (score(x, y) >= 0 && score(x, y) < options.min_match_score)) ok = false;
      }
    }
    if (!ok) continue;
    for (int y : clusters[cb]) {
      cluster_of[y] = ca;
      clusters[ca].push_back(y);
    }
    clusters[cb].clear();
  }
  std::vector<PersonProposal> proposals;
  const int joint_count = n > 0 ? static_cast<int>(parsed[0].candidate.size()) : 0;
  for (const auto& members : clusters) {
    if (static_cast<int>(members.size()) < options.min_birth_views) continue;
    PersonProposal proposal;
    proposal.candidate.assign(graph.view_count(), std::vector<int>(joint_count, -1));
    for (int m : members) proposal.candidate[parsed[m].view] = parsed[m].candidate;
    proposal.view_count = static_cast<int>(members.size());
    proposals.push_back(std::move(proposal));
  }
  // Proposals backed by more views first: they are the most trustworthy births.
  std::stable_sort(proposals.begin(), proposals.end(),
                   [](const PersonProposal& x, const PersonProposal& y) { return x.view_count > y.view_count; });
  return proposals;
}

int DenyingViews(const std::vector<Camera>& cameras, const CandidateGraph& graph, const PersonProposal& proposal,
                 const TriangulatedSkeleton& skeleton, int min_joints, double radius_px) {
  int denying = 0;
  for (int v = 0; v < graph.view_count(); ++v) {
    const std::vector<int>& own = proposal.candidate[v];
    if (std::any_of(own.begin(), own.end(), [](int c) { return c >= 0; })) continue;
    int inside = 0;
    bool detected = false;
    for (size_t j = 0; j < skeleton.valid.size() && !detected; ++j) {
      Eigen::Vector2d px;
      if (!skeleton.valid[j] || !cameras[v].Project(skeleton.position.col(j), &px) || !cameras[v].InImage(px))
        continue;
      ++inside;
      for (const CandidateNode& c : graph.Candidates(v, static_cast<int>(j)))
        detected |= (c.pixel - px).norm() <= radius_px;
    }
    denying += !detected && inside >= min_joints;
  }
  return denying;
}

}  // namespace tcap
