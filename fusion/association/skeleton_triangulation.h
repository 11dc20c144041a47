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

/// True when `a` and `b` (two tracks' joints of one frame) follow one person: at least
/// `min_coinciding` of the joints both have lie within `distance` of each other, and they are
/// more than half of those joints. Counted, not averaged: a duplicate born from a parse that
/// also took the partner's joints has a few far off, and a mean over them kept both for good.
bool FollowOnePerson(const TriangulatedSkeleton& a, const TriangulatedSkeleton& b, int min_coinciding,
                     double distance);

/// True when `a` and `b` (two tracks' joints of one frame) are two parts of one person: they
/// have at least one joint in common and every joint they both have lies within `distance`
/// of each other. Two people's same joint can coincide (a handshake's wrists), but then the
/// rest of those two bodies is seen by both tracks, and apart: an upper body and a lower body
/// that meet at the hip are one person cut in two by a birth from mixed 2D parses (people
/// first seen inside a hug), which tracking alone never joins.
bool CompleteEachOther(const TriangulatedSkeleton& a, const TriangulatedSkeleton& b, double distance);

/// Triangulates every joint of one person from `choice[view][joint]` (candidate index or
/// -1) with the robust multi-view triangulation; the detector scores weight the views.
TriangulatedSkeleton TriangulateSkeleton(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                                         const std::vector<std::vector<int>>& choice,
                                         const TriangulationOptions& options);

}  // namespace tcap
