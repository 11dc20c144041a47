#include "fusion/association/skeleton_triangulation.h"

namespace tcap {

TriangulatedSkeleton TriangulateSkeleton(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                         const std::vector<std::vector<int>>& choice,
                                         const TriangulationOptions& options) {
  const int views = graph.view_count();
  const int joints = views > 0 ? static_cast<int>(choice[0].size()) : 0;
  TriangulatedSkeleton s;
  s.position = Eigen::Matrix3Xd::Zero(3, joints);
  s.quality = Eigen::VectorXd::Zero(joints);
  s.valid.assign(joints, false);
  s.inlier.assign(views, std::vector<bool>(joints, false));
  std::vector<ViewObservation> observations;
  std::vector<int> observation_view;
  for (int j = 0; j < joints; ++j) {
    observations.clear();
    observation_view.clear();
    for (int v = 0; v < views; ++v) {
      const int c = choice[v][j];
      if (c < 0) continue;
      const CandidateNode& node = graph.Candidates(v, j)[c];
      observations.push_back({v, node.pixel, node.score});
      observation_view.push_back(v);
    }
    if (static_cast<int>(observations.size()) < options.min_views) continue;
    const TriangulatedPoint point = Triangulate(cameras, observations, options);
    if (!point.valid) continue;
    s.position.col(j) = point.position;
    s.quality[j] = point.quality;
    s.valid[j] = true;
    ++s.valid_count;
    for (size_t i = 0; i < observations.size(); ++i)
      if (point.inlier[i]) s.inlier[observation_view[i]][j] = true;
  }
  return s;
}

}  // namespace tcap
