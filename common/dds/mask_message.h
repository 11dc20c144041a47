#pragma once
/// @file Between the wire's visibility masks (dds::MaskMessage, plain data in common/dds)
/// and OccupancyMap (common/occupancy): fusion turns each view's rendered map into a message,
/// an edge rebuilds the map (labels + distance transforms) from the message it received.

#include "common/dds/convert.h"
#include "common/geometry/camera.h"
#include "common/occupancy/occupancy_map.h"

namespace tcap {

/// The message of `map`, rendered for `camera` (whose image size is the map's full size:
/// OccupancyMap does not expose it), under `header` (camera_id, frame_id, node id, times).
dds::MaskMessage MaskFromOccupancy(const OccupancyMap& map, const Camera& camera, const dds::Header& header);

/// The occupancy map of a received message (OccupancyMap::FromLabels).
/// @throws std::invalid_argument as FromLabels does (a message that passed
/// dds::ValidateMask does not throw).
OccupancyMap OccupancyFromMask(const dds::MaskMessage& message);

}  // namespace tcap
