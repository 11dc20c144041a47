#pragma once
/// @file Completing a tracked person's joints that its own candidates could not triangulate
/// and that it does not predict, from candidates nobody claimed.

#include <vector>

#include "common/geometry/camera.h"
#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/person_proposals.h"
#include "fusion/association/skeleton_triangulation.h"
#include "fusion/association/track_assignment.h"

namespace tcap {

/// The candidates no tracked person chose: `choices[person][view][joint]` is each person's
/// candidate index (-1: none); the result is [view][joint][candidate], true where unclaimed.
FreeMask UnclaimedCandidates(const CandidateGraph& graph, int joint_count,
                             const std::vector<std::vector<std::vector<int>>>& choices);

/// Completes the joints of one tracked person that the frame's assignment left without a
/// triangulation and that the person does not predict (never seen, or lost): a foot whose
/// ankle two views detected, where the ankle's PAF placed the toe in one of them while the
/// views that see the toe missed the ankle, so no PAF reached their toe candidates. With no
/// prediction there is no tracking edge either, and the joint would stay unknown for good.
///
/// For such a joint j next to a triangulated, `established` joint of the person (its
/// kinematic parent or a child; established: the person's bone ending there is learnt, so it
/// is no fresh birth's guess, whose 2D parses may mix two people), the candidates of j on offer are, per view, the person's own choice (placed by a
/// PAF), or else, in a view where the person has no candidate of j's kinematic neighbours,
/// every candidate of j nobody claimed (`unclaimed[v][j][c]`). Where the person has such a
/// neighbour candidate, its PAF already judged the view's candidates of j and placed none.
/// The two views' candidates whose rays meet, reprojecting within completion_threshold_px
/// in both, within max_limb_length of that neighbour, and that most other views' candidates
/// on offer agree with (same bound), make the joint: it is triangulated (TriangulateJoint)
/// from those views' candidates nearest the meeting point. A pair must hold one of the
/// person's own choices where it has any; without one, min_completion_views views must agree
/// (two unclaimed candidates meet by chance more easily than a PAF-chosen one and a
/// stranger). Joints are visited in index order, so a joint completed can be the neighbour
/// of the next (a big toe, then the small toe).
///
/// Updates `choice` (the person's candidates, [view][joint]), `observed` and `unclaimed`
/// (the candidates taken). Returns the number of joints completed.
int CompleteUnpredictedJoints(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                              const std::vector<int>& parents, const PersonPrediction& prediction,
                              const std::vector<bool>& established, const AssociationOptions& options,
                              FreeMask* unclaimed, std::vector<std::vector<int>>* choice,
                              TriangulatedSkeleton* observed);

}  // namespace tcap
