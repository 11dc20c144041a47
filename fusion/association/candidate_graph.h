#pragma once
/// @file The nodes of the 4D association graph for one frame: every view's 2D joint
/// candidates with their back-projected rays, and the layout's limb graph.

#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// One end of a limb as seen from a joint: the limb index, the joint at the other end,
/// and whether this joint is the limb's A side (the PAF matrix's rows).
struct LimbEnd {
  int limb;
  int other_joint;
  bool is_a_side;
};

/// The limb graph of a layout, prepared for association: a joint order in which every
/// joint after the root touches an earlier one through a limb (breadth-first from the
/// layout's root), and each joint's limbs.
struct LimbGraph {
  explicit LimbGraph(const SkeletonLayout& layout);
  std::vector<int> order;
  std::vector<std::vector<LimbEnd>> limbs_of_joint;
};

/// A 2D candidate with its world ray.
struct CandidateNode {
  Eigen::Vector2d pixel;
  double score;
  Ray ray;
  const std::vector<float>* tau = nullptr;  ///< the detection's occupancy priors (see JointCandidate)
};

/// All candidates of one frame. `views[v][j][c]` is candidate c of joint j in view v;
/// `Paf(v, limb, a, b)` reads the view's PAF matrix (a indexes the limb's A joint).
/// The graph refers to the PAF matrices of `frame` without copying them: the detections
/// must outlive the graph.
class CandidateGraph {
 public:
  /// @throws std::invalid_argument when the detections do not fit the cameras or the
  /// layout (view count, joint count, PAF matrix shapes), naming the view and field.
  CandidateGraph(const std::vector<Camera>& cameras, const SkeletonLayout& layout, const FrameDetections& frame);

  int view_count() const { return static_cast<int>(views_.size()); }
  const std::vector<CandidateNode>& Candidates(int view, int joint) const { return views_[view][joint]; }
  double Paf(int view, int limb, int a, int b) const { return (*pafs_[view])[limb](a, b); }
  /// The person ids the view's occupancy priors refer to (empty: none).
  const std::vector<int>& TauPersonIds(int view) const { return *tau_ids_[view]; }
  /// PAF between candidate `c` of `joint` and candidate `other` of the limb's other end.
  double PafFrom(int view, const LimbEnd& end, int c, int other) const {
    return end.is_a_side ? Paf(view, end.limb, c, other) : Paf(view, end.limb, other, c);
  }

 private:
  std::vector<std::vector<std::vector<CandidateNode>>> views_;
  std::vector<const std::vector<Eigen::MatrixXd>*> pafs_;
  std::vector<const std::vector<int>*> tau_ids_;
};

}  // namespace tcap
