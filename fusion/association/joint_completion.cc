#include "fusion/association/joint_completion.h"

#include <limits>

namespace tcap {
namespace {

// Per view, the candidates of one joint on offer: the person's own choice, or the unclaimed.
using Offer = std::vector<std::vector<int>>;

// Where the person has a candidate of a kinematic neighbour of the joint, that candidate's
// PAF already judged the view's candidates of the joint (the assignment placed none): the
// view offers nothing.
Offer OfferedCandidates(const CandidateGraph& graph, const std::vector<int>& parents, int joint,
                        const FreeMask& unclaimed, const std::vector<std::vector<int>>& choice, bool* has_own) {
  Offer offer(graph.view_count());
  *has_own = false;
  for (int v = 0; v < graph.view_count(); ++v) {
    if (choice[v][joint] >= 0) {
      offer[v] = {choice[v][joint]};
      *has_own = true;
      continue;
    }
    bool judged = parents[joint] >= 0 && choice[v][parents[joint]] >= 0;
    for (size_t k = 0; k < parents.size(); ++k) judged = judged || (parents[k] == joint && choice[v][k] >= 0);
    if (judged) continue;
    for (size_t c = 0; c < unclaimed[v][joint].size(); ++c)
      if (unclaimed[v][joint][c]) offer[v].push_back(static_cast<int>(c));
  }
  return offer;
}

// Reprojection error of `point` in view v against candidate c of `joint` (infinite behind
// the camera or outside its model).
double ReprojectionPx(const std::vector<Camera>& cameras, const CandidateGraph& graph, int v, int joint, int c,
                      const Eigen::Vector3d& point) {
  Eigen::Vector2d pixel;
  if (!cameras[v].Project(point, &pixel)) return std::numeric_limits<double>::infinity();
  return (pixel - graph.Candidates(v, joint)[c].pixel).norm();
}

// The candidate on offer in view v nearest `point` in the image, within max_px, or -1.
int NearestOffered(const std::vector<Camera>& cameras, const CandidateGraph& graph, const Offer& offer, int v,
                   int joint, const Eigen::Vector3d& point, double max_px) {
  int best = -1;
  double best_px = max_px;
  for (int c : offer[v]) {
    const double px = ReprojectionPx(cameras, graph, v, joint, c, point);
    if (px <= best_px) best_px = px, best = c;
  }
  return best;
}

struct Meeting {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int support = 0;  ///< views with a candidate on offer near the point
  double error_px = std::numeric_limits<double>::infinity();
};

// The best point two views' candidates on offer meet at: most supporting views, then the
// smallest two-view reprojection error. support stays 0 when no pair qualifies.
Meeting BestMeeting(const std::vector<Camera>& cameras, const CandidateGraph& graph, const Offer& offer, int joint,
                    bool has_own, const std::vector<std::vector<int>>& choice,
                    const std::vector<Eigen::Vector3d>& neighbours, const AssociationOptions& options) {
  const double max_px = options.completion_threshold_px;
  Meeting best;
  for (int v1 = 0; v1 < graph.view_count(); ++v1) {
    for (int v2 = v1 + 1; v2 < graph.view_count(); ++v2) {
      const bool own_pair = choice[v1][joint] >= 0 || choice[v2][joint] >= 0;
      if (has_own && !own_pair) continue;
      for (int c1 : offer[v1]) {
        for (int c2 : offer[v2]) {
          const Eigen::Vector3d point =
              RayRayMidpoint(graph.Candidates(v1, joint)[c1].ray, graph.Candidates(v2, joint)[c2].ray);
          const double error = std::max(ReprojectionPx(cameras, graph, v1, joint, c1, point),
                                        ReprojectionPx(cameras, graph, v2, joint, c2, point));
          if (error > max_px) continue;
          bool near = false;
          for (const Eigen::Vector3d& n : neighbours) near = near || (point - n).norm() <= options.max_limb_length;
          if (!near) continue;
          int support = 0;
          for (int v = 0; v < graph.view_count(); ++v)
            support += NearestOffered(cameras, graph, offer, v, joint, point, max_px) >= 0;
          if (support > best.support || (support == best.support && error < best.error_px))
            best = {point, support, error};
        }
      }
    }
  }
  return best;
}

std::vector<Eigen::Vector3d> EstablishedNeighbours(const std::vector<int>& parents, const std::vector<bool>& established,
                                                   int joint, const TriangulatedSkeleton& observed) {
  std::vector<Eigen::Vector3d> out;
  const auto usable = [&](int k) { return k >= 0 && observed.valid[k] && established[k]; };
  if (usable(parents[joint])) out.push_back(observed.position.col(parents[joint]));
  for (size_t k = 0; k < parents.size(); ++k)
    if (parents[k] == joint && usable(static_cast<int>(k))) out.push_back(observed.position.col(static_cast<int>(k)));
  return out;
}

}  // namespace

FreeMask UnclaimedCandidates(const CandidateGraph& graph, int joint_count,
                             const std::vector<std::vector<std::vector<int>>>& choices) {
  FreeMask unclaimed(graph.view_count());
  for (int v = 0; v < graph.view_count(); ++v) {
    unclaimed[v].resize(joint_count);
    for (int j = 0; j < joint_count; ++j) unclaimed[v][j].assign(graph.Candidates(v, j).size(), true);
  }
  for (const auto& person : choices)
    for (int v = 0; v < graph.view_count(); ++v)
      for (int j = 0; j < joint_count; ++j)
        if (person[v][j] >= 0) unclaimed[v][j][person[v][j]] = false;
  return unclaimed;
}

int CompleteUnpredictedJoints(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                              const std::vector<int>& parents, const PersonPrediction& prediction,
                              const std::vector<bool>& established, const AssociationOptions& options,
                              FreeMask* unclaimed, std::vector<std::vector<int>>* choice,
                              TriangulatedSkeleton* observed) {
  int completed = 0;
  const double max_px = options.completion_threshold_px;
  for (int j = 0; j < static_cast<int>(parents.size()); ++j) {
    if (observed->valid[j] || prediction.known[j]) continue;
    const std::vector<Eigen::Vector3d> neighbours = EstablishedNeighbours(parents, established, j, *observed);
    if (neighbours.empty()) continue;
    bool has_own = false;
    const Offer offer = OfferedCandidates(graph, parents, j, *unclaimed, *choice, &has_own);
    const Meeting meeting = BestMeeting(cameras, graph, offer, j, has_own, *choice, neighbours, options);
    if (meeting.support < (has_own ? 2 : options.min_completion_views)) continue;
    std::vector<std::vector<int>> trial = *choice;
    std::vector<bool> use_view(graph.view_count(), false);
    for (int v = 0; v < graph.view_count(); ++v) {
      trial[v][j] = NearestOffered(cameras, graph, offer, v, j, meeting.point, max_px);
      use_view[v] = trial[v][j] >= 0;
    }
    TriangulateJoint(cameras, graph, trial, j, use_view, options.triangulation, observed);
    if (!observed->valid[j]) continue;
    for (int v = 0; v < graph.view_count(); ++v) {
      if (!observed->inlier[v][j]) continue;
      (*choice)[v][j] = trial[v][j];
      (*unclaimed)[v][j][trial[v][j]] = false;
    }
    ++completed;
  }
  return completed;
}

}  // namespace tcap
