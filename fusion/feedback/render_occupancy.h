#pragma once
/// @file The occupancy maps of one frame's fitted bodies in every view: each body posed with
/// its mesh (BodyModel::Pose) and all of them rendered into each camera (OccupancyMap::Render).
/// What FusionPipeline::Fit does after its fit with feedback on; the feedback benchmark
/// times it alone.

#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/occupancy/occupancy_map.h"
#include "fusion/fitting/total_fitter.h"

namespace tcap {

/// One map per camera, in `cameras` order, of `bodies` posed with `model`.
/// @throws std::invalid_argument as OccupancyMap::Render does.
std::vector<OccupancyMap> RenderOccupancy(const BodyModel& model, const std::vector<Camera>& cameras,
                                          const std::vector<FittedBody>& bodies, const OccupancyOptions& options);

}  // namespace tcap
