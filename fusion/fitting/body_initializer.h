#pragma once
/// @file A first guess of body parameters from a 3D BODY_25 skeleton, for a person seen
/// for the first time: global orientation from the hips and trunk, translation from the
/// pelvis, and the limb joints turned so that each upper arm, forearm, thigh and shank
/// points along its observed bone. Fitting refines it.

#include "common/body_model/body_model.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// @throws std::invalid_argument unless `skeleton` has 25 joints (Body25Layout()).
/// Joints with confidence 0 are not used; with too few (no pelvis, or no hips and no
/// shoulders) the result is the rest pose at the skeleton's mean point.
BodyModelParams InitializeFromSkeleton(const BodyModel& model, const Skeleton3D& skeleton,
                                       const BodyModelParams& shape = {});

}  // namespace tcap
