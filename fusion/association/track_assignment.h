#pragma once
/// @file Tracking and parsing edges: the candidates of each view given to the people
/// tracked in the previous frame.

#include <vector>

#include "fusion/association/association_options.h"
#include "fusion/association/candidate_graph.h"

namespace tcap {

/// A tracked person's expected 3D joints for the current frame (world metres);
/// known[j] is false for joints without a recent estimate.
struct PersonPrediction {
  Eigen::Matrix3Xd joints;
  std::vector<bool> known;
  int id = -1;  ///< the person's id (for the occupancy priors of Eq. 6)
};

/// Candidate choice of every person in one view: `[person][joint]` = candidate index or -1.
using ViewAssignment = std::vector<std::vector<int>>;

/// Assigns each view's candidates to the tracked people. Joints are visited in the limb
/// graph's order (torso first); a candidate c of joint j is scored for person k by the
/// weighted mean of the terms that exist:
///   tracking  z_t = max(0, 1 - d(X_kj, ray_c) / track_distance)       (point-to-ray edge),
///             with occupancy priors (options.use_occupancy, Zhang et al., ICCV 2021,
///             Eq. 6) z_t * tau_k(c) / (tau_k(c) + sum_{i != k} tau_i(c) w_i(c)) where the
///             candidate carries them: the masks arbitrate between the people who could
///             own c, w_i being person i's tracking edge to c (1 where i lost the joint);
///             unchanged where no contender's mask reaches c;
///   parsing   z_p = mean PAF between c and k's already assigned neighbours in this view.
/// Pairs scoring above min_assignment_score are taken greedily, best first, each candidate
/// and each person's joint at most once. This is the tracking-edge part of 4D association
/// (Zhang et al., CVPR 2020, Sec. 4), solved per view with the limb tree as the bundle.
/// @return one ViewAssignment per view.
std::vector<ViewAssignment> AssignToTrackedPeople(const CandidateGraph& graph, const LimbGraph& limbs,
                                                  const std::vector<PersonPrediction>& people,
                                                  const AssociationOptions& options);

}  // namespace tcap
