#pragma once
/// @file The reprojection part of the quality report (ReprojectionReport explains the
/// measure, its gate and its bias).

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// The gate (px) of a person in one view: max(gate_min_px, gate_fraction * diagonal of
/// the box around `projected`, the person's projected joints).
double MatchGatePx(const std::vector<Eigen::Vector2d>& projected, const QualityOptions& options);

/// Reprojection errors of every frame of `inputs` (inputs checked by the caller).
ReprojectionReport ComputeReprojection(const QualityInputs& inputs, const QualityOptions& options);

}  // namespace tcap::quality
