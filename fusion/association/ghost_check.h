#pragma once
/// @file Ghosts among the tracked people: a "person" whose every detection is somebody
/// else's. Rays of different people's joints in different views cross in empty space (more
/// often the more people there are); a track born there keeps itself alive on their
/// candidates, and the masks its fitted body renders keep them for it with feedback on.

#include <vector>

#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"
#include "fusion/association/skeleton_triangulation.h"
#include "fusion/association/track_assignment.h"

namespace tcap {

/// Marks the ghosts among this frame's tracked people. Person k's evidence is the
/// candidates it was triangulated from (`observed[k].inlier`, `assignment[view][k][joint]`);
/// a candidate is explained by another person when its ray passes within
/// AssociationOptions::ghost_ray_distance of that person's estimate of the same joint. A
/// person with at least ghost_fraction of its candidates explained, and no fewer than
/// min_tracked_joints of them, is a ghost. A real person's joint is on another's ray by
/// coincidence, in one view, not in all of them (on Shelf under 30 % of its candidates in
/// every frame).
/// People are judged from the least evidence up, and a ghost explains nobody; two tracks of
/// one person (FollowOnePerson) do not explain each other: they are merged, not dropped.
/// `considered[k]`: person k was triangulated this frame (others are neither judged nor
/// explain anyone).
/// @return per person, true for a ghost.
std::vector<bool> FindGhosts(const CandidateGraph& graph, const std::vector<ViewAssignment>& assignment,
                             const std::vector<TriangulatedSkeleton>& observed, const std::vector<bool>& considered,
                             const AssociationOptions& options);

}  // namespace tcap
