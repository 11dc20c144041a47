#pragma once
/// @file One limb held by two tracked people at once: a birth inside close contact, from 2D
/// parses that mixed two persons, leaves a track holding the partner's head and shoulders or
/// leg, where the partner's own track has them too.

#include <vector>

#include "fusion/association/skeleton_triangulation.h"

namespace tcap {

/// The joints each tracked person should let go of this frame because another person holds
/// the same limb. A joint of person a is doubly held when the same joint of person b lies
/// within `distance` (metres) and so does that joint's kinematic parent or a child: a joint
/// and its bone, not a lone joint (two people's wrists meet in a handshake; a forearm of
/// each at one place would mean two bodies in one space). Pairs that follow one person
/// (FollowOnePerson) are left to the merge. The person with fewer triangulated joints lets
/// go (the later index on a tie: the younger track); it is the one whose birth went wrong,
/// for the other holds the limb together with the rest of a body. A person lets go only
/// where that joins it to another track as two parts of one person (FollowOnePerson holds
/// without the released joints and did not with them): a person who merely shares a limb
/// with its partner for a moment keeps tracking it (letting go there kept mixed tracks alive
/// and cost a hug's person its arm).
/// `considered[k]`: person k was triangulated this frame.
/// @return [person][joint]: true where the person lets the joint go.
std::vector<std::vector<bool>> FindDoublyHeldJoints(const std::vector<TriangulatedSkeleton>& observed,
                                                   const std::vector<bool>& considered, const std::vector<int>& parents,
                                                   double distance);

}  // namespace tcap
