#include "calibration/extrinsics/pose_graph.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

/// One camera pair's consensus: cam_j_from_cam_i averaged over its agreeing captures.
struct Edge {
  RigidTransform j_from_i;
  int support = 0;
};

bool Agree(const RigidTransform& a, const RigidTransform& b, const PoseGraphOptions& o) {
  const double angle = Eigen::AngleAxisd(a.R.transpose() * b.R).angle() * 180.0 / M_PI;
  const double limit = o.max_translation_m + o.max_translation_fraction * a.t.norm();
  return angle <= o.max_rotation_deg && (a.t - b.t).norm() <= limit;
}

/// The mean of the estimates that agree with the one most others agree with (a consensus,
/// so a capture whose board pose flipped, a planar-PnP ambiguity, does not spoil the edge).
Edge Consensus(const std::vector<RigidTransform>& estimates, const PoseGraphOptions& options) {
  std::vector<int> best;
  for (const RigidTransform& candidate : estimates) {
    std::vector<int> inliers;
    for (size_t k = 0; k < estimates.size(); ++k)
      if (Agree(candidate, estimates[k], options)) inliers.push_back(static_cast<int>(k));
    if (inliers.size() > best.size()) best = inliers;
  }
  Edge edge;
  edge.support = static_cast<int>(best.size());
  if (best.empty()) return edge;
  const Eigen::Quaterniond first(estimates[best[0]].R);
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  Eigen::Vector3d t_sum = Eigen::Vector3d::Zero();
  for (int k : best) {
    Eigen::Quaterniond q(estimates[k].R);
    if (q.dot(first) < 0) q.coeffs() *= -1;  // one hemisphere, so the mean is meaningful
    q_sum += q.coeffs();
    t_sum += estimates[k].t;
  }
  edge.j_from_i.R = Eigen::Quaterniond(q_sum.normalized()).toRotationMatrix();
  edge.j_from_i.t = t_sum / static_cast<double>(best.size());
  return edge;
}

}  // namespace

RigidTransform RigidTransform::Inverse() const { return {R.transpose(), -R.transpose() * t}; }

RigidTransform RigidTransform::operator*(const RigidTransform& other) const { return {R * other.R, R * other.t + t}; }

void PoseGraphOptions::Validate() const {
  if (!(max_rotation_deg > 0)) throw std::invalid_argument("PoseGraphOptions: max_rotation_deg must be > 0");
  if (!(max_translation_m >= 0) || !(max_translation_fraction >= 0) || max_translation_m + max_translation_fraction <= 0)
    throw std::invalid_argument("PoseGraphOptions: max_translation_m and max_translation_fraction must be >= 0, one > 0");
}

PoseGraph ChainCameraPoses(const std::vector<std::vector<std::optional<RigidTransform>>>& object_in_cam,
                           int reference, const PoseGraphOptions& options) {
  options.Validate();
  const int n = object_in_cam.empty() ? 0 : static_cast<int>(object_in_cam[0].size());
  for (const auto& capture : object_in_cam)
    if (static_cast<int>(capture.size()) != n) throw std::invalid_argument("ChainCameraPoses: ragged captures");
  if (reference < 0 || reference >= n) throw std::invalid_argument("ChainCameraPoses: reference camera out of range");
  std::vector<std::vector<Edge>> edges(n, std::vector<Edge>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      std::vector<RigidTransform> estimates;
      for (const auto& capture : object_in_cam)
        if (capture[i] && capture[j]) estimates.push_back(*capture[j] * capture[i]->Inverse());
      edges[i][j] = Consensus(estimates, options);
    }
  PoseGraph graph;
  graph.cam_from_reference.assign(n, std::nullopt);
  graph.parent.assign(n, -1);
  graph.support.assign(n, 0);
  graph.cam_from_reference[reference] = RigidTransform{};
  // Prim's algorithm on the support: the best-supported edge out of the tree goes next.
  for (int added = 1; added < n; ++added) {
    int from = -1, to = -1, best = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n && graph.cam_from_reference[i]; ++j)
        if (!graph.cam_from_reference[j] && edges[i][j].support > best) best = edges[i][j].support, from = i, to = j;
    if (to < 0) break;  // the rest never shares a capture with the tree
    graph.cam_from_reference[to] = edges[from][to].j_from_i * *graph.cam_from_reference[from];
    graph.parent[to] = from;
    graph.support[to] = best;
  }
  return graph;
}

}  // namespace tcap
