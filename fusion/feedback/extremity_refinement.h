#pragma once
/// @file The fitted hands and head refining the tracked skeleton's extremities (Zhang et
/// al., ICCV 2021, Section 6), where the fit runs behind association: the live fusion node
/// fits frame t (once its hand and face observations have arrived) while it already tracks
/// t + 1. The fitted-minus-triangulated offset of a wrist or of the head changes slowly (it
/// is mostly the body detector's bias at those joints), so it is carried to the latest frame.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "common/skeleton/detections.h"

namespace tcap {

/// Joint targets for FourDAssociator::RefineJoints in the latest frame:
///   target_j = latest_j + (fitted_j - at_fit_j)
/// for each joint flagged in `refine` that both skeletons estimated (confidence > 0); the
/// flags of the others are cleared. `fitted` (3 x J) and `refine` (J) are
/// RefinedExtremities' for the fit of `at_fit`, the skeleton the fit started from; `latest`
/// is the same person's skeleton in the latest frame.
/// @throws std::invalid_argument when the sizes disagree.
std::pair<Eigen::Matrix3Xd, std::vector<bool>> CarryRefinement(const Eigen::Matrix3Xd& fitted,
                                                              std::vector<bool> refine, const Skeleton3D& at_fit,
                                                              const Skeleton3D& latest);

}  // namespace tcap
