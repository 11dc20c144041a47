#pragma once
/// @file Bone-length consistency: a tracked person's joints checked against the bone
/// lengths learnt for that person, and repaired where one view misleads.

#include <vector>

#include "common/geometry/camera.h"
#include "fusion/association/association_options.h"
#include "fusion/association/skeleton_triangulation.h"
#include "fusion/tracking/person_track.h"

namespace tcap {

/// How far a bone may deviate from its learnt `length` (metres):
/// max(bone_tolerance_min, bone_tolerance_fraction * length).
double BoneTolerance(double length, const AssociationOptions& options);

/// True when `skeleton` (a newborn's first triangulation) has another body than the one
/// learnt for `track`: of the bones measured from two or more views at both ends that the
/// track has learnt, at least two deviate beyond BoneTolerance and they make more than half
/// of the compared bones' learnt length (the short bones of the face and feet, inside the
/// tolerance's floor whoever they belong to, say little about a body). People do not change
/// size, so such a newborn is somebody else (or the track learnt a ghost's body), whatever
/// their position says; one odd bone is this frame's association error.
bool ContradictsBody(const PersonTrack& track, const TriangulatedSkeleton& skeleton, const std::vector<int>& parents,
                     const AssociationOptions& options);

/// Visits joints parents-first (`kinematic_order`). A joint whose bone to its parent (this
/// frame's estimate, else the track's) deviates from the track's learnt length by more than
/// BoneTolerance is re-triangulated leaving out each of its views in turn; the consistent
/// result closest to the learnt length is kept, and when there is none the joint is dropped
/// for this frame (the track holds it).
/// Until a bone's length is learnt, it only has to be shorter than max_limb_length.
/// A joint whose parent is unknown is held to its nearest known ancestor instead: it may lie
/// no further away than the bones between them reach end to end (learnt length plus
/// tolerance, or max_limb_length), and is repaired or dropped the same way.
/// A joint that no such repair saves, measured from two or more views against a parent seen
/// in two or more views this frame, is reported to the track (PersonTrack::ContradictBone):
/// when such contradictions persist and agree, the learnt length was the error, the track
/// relearns it and the joint is kept.
/// A dropped joint keeps its `inlier` flags on purpose: its candidates stay claimed by this
/// person for the frame, so they cannot seed a spurious new person (a stray wrist is never
/// a birth: births need min_birth_joints joints).
/// `choice[v][j]` is the candidate of joint j used in view v, as for TriangulateSkeleton.
void EnforceBoneLengths(const std::vector<Camera>& cameras, const CandidateGraph& graph,
                        const std::vector<std::vector<int>>& choice, const std::vector<int>& kinematic_order,
                        const std::vector<int>& parents, PersonTrack* track, const AssociationOptions& options,
                        TriangulatedSkeleton* observed);

}  // namespace tcap
