#pragma once
/// @file Multi-view triangulation of one point: weighted DLT, Gauss-Newton refinement of
/// the reprojection error, and a robust variant that rejects outlier views.

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Options of Triangulate(). Defaults suit body joints seen by 1000-px cameras 2-6 m away.
struct TriangulationOptions {
  /// Fewest views a point needs (>= 2).
  int min_views = 2;
  /// Reject views whose reprojection error exceeds this (pixels) by consensus over view
  /// pairs. 0 disables the robust step (plain weighted DLT + refinement on all views).
  double outlier_threshold_px = 30.0;
  /// Gauss-Newton iterations on the weighted reprojection error after the DLT (0 = none).
  int refine_iterations = 3;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// A 2D observation of the point: the camera's index in the rig, the measured
/// (distorted) pixel and a non-negative weight (the detector score).
struct ViewObservation {
  int camera = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double weight = 1.0;
};

/// Result of Triangulate().
struct TriangulatedPoint {
  bool valid = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// inlier[i] is true when observation i was used for `position`.
  std::vector<bool> inlier;
  int inlier_count = 0;
  /// Weighted mean reprojection error of the inliers (pixels).
  double reprojection_error_px = 0.0;
  /// In [0, 1]: grows with the inliers' mean weight and the number of inlier views, shrinks
  /// with the reprojection error relative to `outlier_threshold_px` (30 px when robust is off).
  double quality = 0.0;
};

/// Triangulates one point from >= min_views observations. The linear solution minimises
/// sum_i w_i^2 |A_i X|^2 with A_i the two DLT rows of view i (Hartley & Zisserman, Sec. 12.2),
/// each row normalised so that views at different distances count alike. With the robust
/// step, every view pair proposes a point, the proposal whose inliers (reprojection error
/// below the threshold) carry the most weight wins, and the point is re-solved on those.
/// Points behind an inlier camera are rejected. Observations must index into `cameras`.
/// @throws std::invalid_argument for invalid options, std::out_of_range for a bad camera index.
TriangulatedPoint Triangulate(const std::vector<Camera>& cameras, const std::vector<ViewObservation>& observations,
                              const TriangulationOptions& options = {});

}  // namespace tcap
