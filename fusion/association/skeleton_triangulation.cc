#include "fusion/association/skeleton_triangulation.h"

namespace tcap {

TriangulatedSkeleton EmptyTriangulatedSkeleton(int view_count, int joint_count) {
  TriangulatedSkeleton s;
  s.position = Eigen::Matrix3Xd::Zero(3, joint_count);
  s.quality = Eigen::VectorXd::Zero(joint_count);
  s.valid.assign(joint_count, false);
  s.inlier.assign(view_count, std::vector<bool>(joint_count, false));
  return s;
}

void TriangulateJoint(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                      const std::vector<std::vector<int>>& choice, int joint, const std::vector<bool>& use_view,
                      const TriangulationOptions& options, TriangulatedSkeleton* s) {
  if (s->valid[joint]) --s->valid_count;
  s->valid[joint] = false;
  s->quality[joint] = 0;
  std::vector<ViewObservation> observations;
  std::vector<int> observation_view;
  for (int v = 0; v < graph.view_count(); ++v) {
    s->inlier[v][joint] = false;
    const int c = choice[v][joint];
    if (c < 0 || !use_view[v]) continue;
    const CandidateNode& node = graph.Candidates(v, joint)[c];
    observations.push_back({v, node.pixel, node.score});
    observation_view.push_back(v);
  }
  if (static_cast<int>(observations.size()) < options.min_views) return;
  const TriangulatedPoint point = Triangulate(cameras, observations, options);
  if (!point.valid) return;
  s->position.col(joint) = point.position;
  s->quality[joint] = point.quality;
  s->valid[joint] = true;
  ++s->valid_count;
  for (size_t i = 0; i < observations.size(); ++i)
    if (point.inlier[i]) s->inlier[observation_view[i]][joint] = true;
}

void PlaceOnRay(const CandidateNode& node, int view, int joint, const Eigen::Vector3d& near, TriangulatedSkeleton* s) {
  if (!s->valid[joint]) ++s->valid_count;
  s->position.col(joint) = node.ray.origin + (near - node.ray.origin).dot(node.ray.direction) * node.ray.direction;
  s->quality[joint] = kSingleViewQuality * node.score;
  s->valid[joint] = true;
  for (auto& row : s->inlier) row[joint] = false;
  s->inlier[view][joint] = true;
}

namespace {

int InlierViews(const TriangulatedSkeleton& s, int joint) {
  int views = 0;
  for (const auto& row : s.inlier) views += row[joint];
  return views;
}

}  // namespace

bool MultiViewBone(const TriangulatedSkeleton& s, int joint, int parent) {
  return s.valid[joint] && s.valid[parent] && InlierViews(s, joint) >= 2 && InlierViews(s, parent) >= 2;
}

void DropJoint(int joint, TriangulatedSkeleton* s) {
  if (!s->valid[joint]) return;
  s->valid[joint] = false;
  s->quality[joint] = 0;
  --s->valid_count;
}

bool FollowOnePerson(const TriangulatedSkeleton& a, const TriangulatedSkeleton& b, double distance) {
  int shared = 0, coinciding = 0;
  for (size_t j = 0; j < a.valid.size() && j < b.valid.size(); ++j) {
    if (!a.valid[j] || !b.valid[j]) continue;
    ++shared;
    coinciding += (a.position.col(static_cast<Eigen::Index>(j)) - b.position.col(static_cast<Eigen::Index>(j))).norm() <
                  distance;
  }
  return coinciding > 0 && 2 * coinciding > shared;
}

TriangulatedSkeleton TriangulateSkeleton(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                         const std::vector<std::vector<int>>& choice,
                                         const TriangulationOptions& options) {
  const int views = graph.view_count();
  const int joints = views > 0 ? static_cast<int>(choice[0].size()) : 0;
  TriangulatedSkeleton s = EmptyTriangulatedSkeleton(views, joints);
  const std::vector<bool> all_views(views, true);
  for (int j = 0; j < joints; ++j) TriangulateJoint(cameras, graph, choice, j, all_views, options, &s);
  return s;
}

}  // namespace tcap
