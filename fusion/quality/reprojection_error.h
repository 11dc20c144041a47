#pragma once
/// @file The reprojection part of the quality report (ReprojectionReport explains the
/// measure, its gate and its bias).

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// The gate (px) of a person in one view: max(gate_min_px, gate_fraction * diagonal of
/// the box around `projected`, the person's projected joints).
double MatchGatePx(const std::vector<Eigen::Vector2d>& projected, const QualityOptions& options);

/// One person's joints projected into one view (ProjectPerson).
struct ProjectedPerson {
  std::vector<Eigen::Vector2d> pixels;  ///< per layout joint; zero where not projected
  std::vector<bool> in_image;           ///< the joint is estimated and projects inside the image
  double gate_px = 0.0;                 ///< MatchGatePx of every projected joint, off-image ones too
};

/// Projects the joints of `person` with confidence > 0 into `camera` (lens distortion
/// included) and sizes its match gate.
ProjectedPerson ProjectPerson(const Camera& camera, const Skeleton3D& person, const QualityOptions& options);

/// Matches the people's joint `j` to the view's candidates of `j` (those scoring above
/// options.min_candidate_score): greedy one-to-one in increasing distance, inside each
/// person's gate, over the people whose joint j is in the image. Entry k is person k's
/// candidate index, -1 where none matched.
std::vector<int> MatchJointCandidates(const std::vector<ProjectedPerson>& people,
                                      const std::vector<JointCandidate>& candidates, int j,
                                      const QualityOptions& options);

/// Reprojection errors of every frame of `inputs` (inputs checked by the caller).
ReprojectionReport ComputeReprojection(const QualityInputs& inputs, const QualityOptions& options);

}  // namespace tcap::quality
