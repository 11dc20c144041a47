#pragma once
/// @file How often a track's hands and face were observed (PartRate).

#include <array>
#include <vector>

#include "fusion/quality/track_samples.h"

namespace tcap::quality {

/// Per body part (BodyPart order): the fraction of the track's frames with an observation
/// carrying its id in at least one view, and the number of distinct views observing it
/// averaged over those frames. NaN for everything when `inputs.parts_recorded` is false.
std::array<PartRate, kPartKinds> MeasurePartRates(const QualityInputs& inputs, const TrackSamples& track);

/// The rates of several tracks pooled over their frames (each track weighted by its frame
/// count); NaN when `frames` sum to 0 or any rate is NaN.
std::array<PartRate, kPartKinds> PoolPartRates(const std::vector<std::array<PartRate, kPartKinds>>& rates,
                                               const std::vector<std::size_t>& frames);

}  // namespace tcap::quality
