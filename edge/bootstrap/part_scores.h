#pragma once
/// @file The two agreement scores of hand bootstrapping (Zhang et al., ICCV 2021, Section
/// 4.2): cross-modality zeta (Eq. 2) between the keypoint detector and the pose regressor,
/// and cross-scale xi (Eq. 3) between the body detector's wrist and the hand's wrist.

#include <Eigen/Core>

#include "common/parts/part_observation.h"

namespace tcap {

/// Eq. 2: zeta = mean_j max(0, 1 - 2 |S_regr,j - S_dect,j| / diag) over the keypoints both
/// modalities give (detected confidence > 0; columns of 2 x N or 3 x N pixel matrices).
/// 0 when none is shared. diag is the RoI diagonal (pixels, > 0).
double CrossModalityScore(const Eigen::Matrix2Xd& regressed, const Eigen::Matrix3Xd& detected, double diag);

/// Eq. 3: xi = max(0, 1 - 2 |S_wrist_body - S_wrist_hand| / diag).
double CrossScaleScore(const Eigen::Vector2d& body_wrist, const Eigen::Vector2d& hand_wrist, double diag);

}  // namespace tcap
