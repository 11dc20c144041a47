#include "fusion/association/candidate_graph.h"

#include <queue>
#include <stdexcept>
#include <string>

namespace tcap {

LimbGraph::LimbGraph(const SkeletonLayout& layout) : limbs_of_joint(layout.joint_count()) {
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    limbs_of_joint[a].push_back({k, b, true});
    limbs_of_joint[b].push_back({k, a, false});
  }
  std::vector<bool> seen(layout.joint_count(), false);
  std::queue<int> queue;
  queue.push(layout.root);
  seen[layout.root] = true;
  while (!queue.empty()) {
    const int j = queue.front();
    queue.pop();
    order.push_back(j);
    for (const LimbEnd& end : limbs_of_joint[j])
      if (!seen[end.other_joint]) seen[end.other_joint] = true, queue.push(end.other_joint);
  }
  for (int j = 0; j < layout.joint_count(); ++j)  // joints without limbs come last
    if (!seen[j]) order.push_back(j);
}

CandidateGraph::CandidateGraph(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                               const FrameDetections& frame) {
  if (frame.size() != cameras.size())
    throw std::invalid_argument("detections have " + std::to_string(frame.size()) + " views but the rig has " +
                                std::to_string(cameras.size()) + " cameras");
  views_.resize(frame.size());
  pafs_.resize(frame.size());
  tau_ids_.resize(frame.size());
  for (size_t v = 0; v < frame.size(); ++v) {
    const ViewDetections& det = frame[v];
    const std::string where = "view " + std::to_string(v) + " (camera '" + cameras[v].name() + "'): ";
    if (const auto error = DetectionsShapeError(det, layout)) throw std::invalid_argument(where + *error);
    pafs_[v] = &det.pafs;
    tau_ids_[v] = &det.tau_person_ids;
    views_[v].resize(layout.joint_count());
    for (int j = 0; j < layout.joint_count(); ++j) {
      auto& nodes = views_[v][j];
      nodes.reserve(det.candidates[j].size());
      for (const JointCandidate& c : det.candidates[j]) {
        nodes.push_back({c.pixel, c.score, cameras[v].BackProject(c.pixel), &c.tau});
      }
    }
  }
}

}  // namespace tcap
