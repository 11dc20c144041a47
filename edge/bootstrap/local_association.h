#pragma once
/// @file The edge's own association of fused 3D skeletons to its 2D body detections.
///
/// Fusion's 4D association knows which candidate of which view every person was built
/// from, but the Skeletons topic carries only the 3D joints, not those per-view
/// associations. An edge needs them for RoI_alpha (a hand's RoI hangs from an associated
/// wrist, a head's from an associated head joint), so it re-derives them locally: each
/// skeleton joint is projected into the edge's camera and matched to the frame's body
/// detections of that joint. This is the edge-side stand-in for fusion's association
/// record; where the two disagree (crowded joints, a candidate fusion rejected), the edge's
/// answer is what its RoIs use.

#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "edge/bootstrap/roi_alpha.h"

namespace tcap {

/// The people of `skeletons` as `camera` sees them, one PersonInView per skeleton in the
/// same order (id and joints copied). A joint is associated to a candidate of the same
/// joint of `detections` when the joint has confidence > 0, projects in front of the camera
/// and the candidate lies within `max_pixels` of that projection; per joint the matching is
/// one to one, greedy by distance (the closest person/candidate pair first), so a candidate
/// goes to the person whose projection is nearest to it and a person takes its nearest
/// candidate not already taken. `associated` holds the candidate's pixel and score, or
/// zeros where the joint was not associated. Joints the detections do not have (fewer
/// candidate lists than skeleton joints) stay unassociated.
/// @throws std::invalid_argument when max_pixels is not > 0 or skeletons differ in joint count.
std::vector<PersonInView> AssociateInView(const Camera& camera, const std::vector<Skeleton3D>& skeletons,
                                          const ViewDetections& detections, double max_pixels = 25.0);

}  // namespace tcap
