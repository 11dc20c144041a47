#pragma once
/// @file Which tracked person is which true person, for scoring a run against its ground
/// truth (the synthetic benches).

#include <Eigen/Core>
#include <vector>

#include "common/skeleton/detections.h"

namespace tcap {

/// For each BODY_25 skeleton, the index of the true person it is, or -1: a one-to-one
/// assignment (Hungarian) on the distance between pelvises (MidHip), kept where it is
/// within `max_distance_m`. A skeleton whose pelvis was not estimated matches nobody.
/// `true_body25` holds each true person's 3 x 25 joints.
std::vector<int> MatchTracksToTruth(const std::vector<Skeleton3D>& skeletons,
                                    const std::vector<Eigen::Matrix3Xd>& true_body25, double max_distance_m = 0.5);

}  // namespace tcap
