#include "fusion/association/motion_check.h"

namespace tcap {
namespace {

/// The views of one joint by whom they agree with: the track's expected point (their ray
/// passes near it) or this frame's solution (they are its inliers); a ray can pass near both.
struct ViewSplit {
  std::vector<bool> near;       ///< [view]: the assigned candidate's ray passes near the expected point
  int near_count = 0;
  int strongest_track_only = -1;  ///< the strongest near view that is not an inlier
  double strongest_score = 0;     ///< its detector score
  double solution = 0;            ///< detector scores of the inlier views, summed
};

ViewSplit SplitViews(const CandidateGraph& graph, const std::vector<std::vector<int>>& choice, int joint,
                     const Eigen::Vector3d& expected, double track_distance, const TriangulatedSkeleton& observed) {
  ViewSplit split;
  split.near.assign(graph.view_count(), false);
  for (int v = 0; v < graph.view_count(); ++v) {
    const int c = choice[v][joint];
    if (c < 0) continue;
    const CandidateNode& node = graph.Candidates(v, joint)[c];
    const bool inlier = observed.inlier[v][joint];
    if (inlier) split.solution += node.score;
    if (PointRayDistance(expected, node.ray) > track_distance) continue;
    split.near[v] = true;
    ++split.near_count;
    if (!inlier && node.score > split.strongest_score) split.strongest_score = node.score, split.strongest_track_only = v;
  }
  return split;
}

/// Detector scores of the views that are inliers of `joint` in `a` but not in `b`, summed.
double ScoreOfInliersOnlyIn(const CandidateGraph& graph, const std::vector<std::vector<int>>& choice, int joint,
                            const TriangulatedSkeleton& a, const TriangulatedSkeleton& b) {
  double sum = 0;
  for (int v = 0; v < graph.view_count(); ++v)
    if (a.inlier[v][joint] && !b.inlier[v][joint]) sum += graph.Candidates(v, joint)[choice[v][joint]].score;
  return sum;
}

/// Re-solves `joint` from the views that agree with `expected` when they outweigh the
/// joint's inliers (PreferTrackConsistentViews). Track views that agree among themselves
/// are triangulated and weighed against the solution's inliers that are not theirs; else
/// the single strongest track view that is not an inlier is weighed against all of them.
void ResolveFromTrackViews(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                           const std::vector<std::vector<int>>& choice, int joint, const Eigen::Vector3d& expected,
                           const AssociationOptions& options, TriangulatedSkeleton* observed) {
  const ViewSplit split = SplitViews(graph, choice, joint, expected, options.track_distance, *observed);
  if (split.strongest_track_only < 0) return;
  if (split.near_count >= 2) {
    TriangulatedSkeleton trial = *observed;
    TriangulateJoint(cameras, graph, choice, joint, split.near, options.triangulation, &trial);
    if (trial.valid[joint] && (trial.position.col(joint) - expected).norm() <= options.track_distance) {
      if (ScoreOfInliersOnlyIn(graph, choice, joint, trial, *observed) >
          ScoreOfInliersOnlyIn(graph, choice, joint, *observed, trial))
        *observed = std::move(trial);
      return;
    }
  }
  if (split.strongest_score <= split.solution) return;
  const int v = split.strongest_track_only;
  PlaceOnRay(graph.Candidates(v, joint)[choice[v][joint]], v, joint, expected, observed);
}

}  // namespace

ExpectedJoints::ExpectedJoints(const PersonPrediction& prediction, const std::vector<int>& parents)
    : prediction_(prediction), parents_(parents), shift_(Eigen::Matrix3Xd::Zero(3, prediction.joints.cols())) {}

Eigen::Vector3d ExpectedJoints::Inherited(int joint) const {
  return parents_[joint] >= 0 ? Eigen::Vector3d(shift_.col(parents_[joint])) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d ExpectedJoints::At(int joint) const { return prediction_.joints.col(joint) + Inherited(joint); }

void ExpectedJoints::Settle(int joint, const TriangulatedSkeleton& observed) {
  shift_.col(joint) = observed.valid[joint] && prediction_.known[joint]
                          ? Eigen::Vector3d(observed.position.col(joint) - prediction_.joints.col(joint))
                          : Inherited(joint);
}

void PreferTrackConsistentViews(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                const std::vector<std::vector<int>>& choice, const std::vector<int>& kinematic_order,
                                const std::vector<int>& parents, const PersonPrediction& prediction,
                                const PersonTrack& track, const AssociationOptions& options,
                                TriangulatedSkeleton* observed) {
  ExpectedJoints expected(prediction, parents);
  for (int j : kinematic_order) {
    // Only a fresh multi-view estimate is worth more than this frame's views.
    const bool checked = observed->valid[j] && prediction.known[j] && track.MultiViewAge(j) < options.joint_hold_frames;
    if (checked && (observed->position.col(j) - expected.At(j)).norm() > options.track_distance)
      ResolveFromTrackViews(cameras, graph, choice, j, expected.At(j), options, observed);
    expected.Settle(j, *observed);
  }
}

}  // namespace tcap
