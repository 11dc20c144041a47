#pragma once
/// @file Motion consistency of a tracked person's joints: where some views agree on a joint
/// far from where the track predicts it while other views agree with the prediction, the
/// views that agree with the track are believed when they carry more detector evidence.
/// Close interaction is where this matters: two weak candidates of two views can agree on
/// a point (another person's wrist, or a ghost of two people's limbs) while the strong
/// candidate of a third view still sees the tracked wrist where it was.

#include <vector>

#include "common/geometry/camera.h"
#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/skeleton_triangulation.h"
#include "fusion/tracking/person_track.h"

namespace tcap {

/// Where a tracked person's joints are expected in this frame, settled joint by joint in
/// kinematic order: a joint's prediction moved by this frame's displacement of its parent
/// from the parent's prediction, so that a person walking or turning fast carries their arms
/// along (a joint without an estimate this frame rides with its parent). The prediction
/// alone lags a moving body: its velocity is damped, and a joint seen in one view keeps the
/// depth it is placed at.
class ExpectedJoints {
 public:
  /// `prediction` and `parents` must outlive this object.
  ExpectedJoints(const PersonPrediction& prediction, const std::vector<int>& parents);
  /// Where `joint` is expected; its parent must be settled first.
  Eigen::Vector3d At(int joint) const;
  /// Takes `joint`'s estimate in `observed` (or, without one, its parent's displacement) as
  /// its displacement this frame, for its children.
  void Settle(int joint, const TriangulatedSkeleton& observed);

 private:
  Eigen::Vector3d Inherited(int joint) const;

  const PersonPrediction& prediction_;
  const std::vector<int>& parents_;
  Eigen::Matrix3Xd shift_;  ///< per joint, settled: this frame's displacement from the prediction
};

/// Joints are visited parents first (`kinematic_order`, `parents`) and expected where
/// ExpectedJoints puts them. A joint
/// of `observed` farther than AssociationOptions::track_distance from where it is expected
/// (and whose track estimate is a recent multi-view one) is weighed against the track: the
/// assigned views whose candidate rays pass within track_distance of the expected point
/// side with the track, the joint's inliers with this frame's solution, and detector
/// scores are the weights.
///  - Track views that triangulate together near the expected point replace the solution
///    when their inliers outweigh the solution's inliers that are not theirs.
///  - Otherwise the strongest track view that is not an inlier replaces it when its score
///    alone outweighs all the solution's inliers (PlaceOnRay, nearest the point): two weak
///    views that agree on another person's wrist lose to one strong view of the tracked one.
/// A joint that moved fast and that every view agrees on is left as it is.
/// `choice[v][j]` is the candidate of joint j used in view v, as for TriangulateSkeleton.
void PreferTrackConsistentViews(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                const std::vector<std::vector<int>>& choice, const std::vector<int>& kinematic_order,
                                const std::vector<int>& parents, const PersonPrediction& prediction,
                                const PersonTrack& track, const AssociationOptions& options,
                                TriangulatedSkeleton* observed);

}  // namespace tcap
