#pragma once
/// @file Speed and jitter of one track's joints (JointMotion).

#include <vector>

#include "fusion/quality/track_samples.h"

namespace tcap::quality {

/// Per joint of `joint_count`: mean speed from first differences over frame pairs
/// (f, f + 1) and mean acceleration from second differences over frame triples
/// (f - 1, f, f + 1), both only where the track exists and the joint is estimated in
/// every frame of the pair or triple; frame gaps are never bridged. `fps` <= 0 gives
/// NaN means (the sample counts are still filled in).
std::vector<JointMotion> MeasureMotion(const TrackSamples& track, int joint_count, double fps);

/// The mean acceleration and speed over `joints`, each joint weighted by its acceleration
/// sample count (NaN when there are none).
JointMotion PoolMotion(const std::vector<JointMotion>& joints);

}  // namespace tcap::quality
