#pragma once
/// @file Crossed limbs: two tracked people who each follow the other's limb from a joint
/// on (a start inside a hug, a limb carried over while hidden), put right by the PAFs.

#include <vector>

#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/track_assignment.h"

namespace tcap {

/// Tracking edges keep a joint on whatever it followed last frame: a person who follows
/// the other's ankle from their knee on keeps it for good, since the tracking edge of the
/// wrong candidate beats the parsing edge of the right one (AssignToTrackedPeople's
/// weighted mean). The PAFs still tell: in every view that sees both, each person's knee is
/// linked to the other's ankle. For every pair of people and every joint j (parents first)
/// with a PAF limb to its kinematic parent p, each view where both people have j and p
/// assigned votes by the gain
///   g = PAF(p_a, j_b) + PAF(p_b, j_a) - PAF(p_a, j_a) - PAF(p_b, j_b)
/// of exchanging their j. When at least options.min_swap_views views gain more than
/// options.min_swap_paf_gain and no view loses more than it, the two people exchange the
/// candidates of j and of every joint below j, in every view. A limb carried over while
/// hidden does not vote: its own joint is not detected in that view.
/// `assignment` is AssignToTrackedPeople's result (`[view][person][joint]`).
/// @return the number of exchanges made.
int SwapCrossedLimbs(const CandidateGraph& graph, const LimbGraph& limbs, const std::vector<int>& parents,
                     const std::vector<int>& kinematic_order, const AssociationOptions& options,
                     std::vector<ViewAssignment>* assignment);

}  // namespace tcap
