#pragma once
/// @file A person's 3D joints from the candidates chosen for them in each view.

#include <vector>

#include "common/geometry/camera.h"
#include "common/geometry/triangulation.h"
#include "fusion/association/candidate_graph.h"

namespace tcap {

/// A person's joints triangulated in one frame.
struct TriangulatedSkeleton {
  Eigen::Matrix3Xd position;          ///< world metres, one column per joint
  Eigen::VectorXd quality;            ///< TriangulatedPoint::quality, 0 where invalid
  std::vector<bool> valid;            ///< per joint
  int valid_count = 0;
  std::vector<std::vector<bool>> inlier;  ///< [view][joint]: the view's candidate was used
};

/// Quality of a joint placed on a single view's ray: it counts as seen, with less weight
/// than a triangulation.
inline constexpr double kSingleViewQuality = 0.3;

/// A skeleton with no valid joint, shaped for `view_count` views and `joint_count` joints.
TriangulatedSkeleton EmptyTriangulatedSkeleton(int view_count, int joint_count);

/// (Re-)triangulates one joint of `s` from the candidates `choice[v][joint]` of the views
/// with use_view[v]; the joint ends invalid when they do not suffice.
void TriangulateJoint(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                      const std::vector<std::vector<int>>& choice, int joint, const std::vector<bool>& use_view,
                      const TriangulationOptions& options, TriangulatedSkeleton* s);

/// Places `joint` of `s` on the ray of `node` (view `view`'s candidate) where the ray passes
/// closest to `near`: depth from `near`, direction from the detection. That view becomes the
/// joint's only inlier; quality kSingleViewQuality x the detector score.
void PlaceOnRay(const CandidateNode& node, int view, int joint, const Eigen::Vector3d& near, TriangulatedSkeleton* s);

/// True when the bone from `parent` to `joint` is measured: both valid and each seen in two
/// or more views (a single view's joint is placed from the track's guess and would teach the
/// model its own guess).
bool MultiViewBone(const TriangulatedSkeleton& s, int joint, int parent);

/// Marks `joint` invalid for this frame. Its `inlier` flags are left as they are: the caller
/// decides whether its candidates stay claimed.
void DropJoint(int joint, TriangulatedSkeleton* s);

/// True when `a` and `b` (two tracks' joints of one frame) follow one person: more than half
/// of the joints both have, and one at least, lie within `distance` of each other. Counted,
/// not averaged: a duplicate born from a parse that also took the partner's joints has a few
/// far off, and a mean over them kept both for good. Two parts of one person (an upper and a
/// lower body that a birth from mixed 2D parses cut apart, meeting at the hip) have few
/// joints in common, and those coincide. Two people's same joint can coincide (a handshake's
/// wrists), but then the rest of those bodies is in both tracks too, and apart.
bool FollowOnePerson(const TriangulatedSkeleton& a, const TriangulatedSkeleton& b, double distance);

/// Triangulates every joint of one person from `choice[view][joint]` (candidate index or
/// -1) with the robust multi-view triangulation; the detector scores weight the views.
TriangulatedSkeleton TriangulateSkeleton(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                         const std::vector<std::vector<int>>& choice,
                                         const TriangulationOptions& options);

}  // namespace tcap
