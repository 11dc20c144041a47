#pragma once
/// @file Bundle adjustment of a rig's camera poses and the 3D points they share (Triggs et
/// al., "Bundle Adjustment - A Modern Synthesis", 2000), in Ceres with a robust loss;
/// intrinsics are fixed, so observations are undistorted normalised image coordinates.

#include <Eigen/Core>
#include <vector>

namespace tcap {

/// One point seen by one camera: normalised, undistorted coordinates (K^-1 x) and the
/// camera's focal lengths, which turn the residual into pixels.
struct BundleObservation {
  int camera = 0;
  int point = 0;
  Eigen::Vector2d normalized = Eigen::Vector2d::Zero();
  Eigen::Vector2d focal = Eigen::Vector2d::Ones();
};

/// The unknowns and their observations. Poses are cam_from_world (X_cam = R X + t).
struct RigBundle {
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<Eigen::Vector3d> translations;
  std::vector<Eigen::Vector3d> points;
  std::vector<BundleObservation> observations;
};

/// Options of AdjustBundle.
struct BundleOptions {
  /// Huber loss scale (pixels): residuals beyond it count linearly, so mismatched keypoints
  /// (another person's joint) pull little.
  double loss_px = 3.0;
  int max_iterations = 100;
  /// The camera whose pose stays fixed, and the one whose translation keeps its length (it
  /// moves on a sphere): together they fix the gauge, rotation, position and scale, which
  /// the images cannot (the world frame gives them later). -1: none.
  int fixed_camera = 0;
  int fixed_baseline_camera = -1;
};

/// Refines every camera pose but the fixed one and every point, in place; returns each
/// observation's reprojection error (pixels) after the adjustment.
/// @throws std::invalid_argument for an observation indexing a missing camera or point.
std::vector<double> AdjustBundle(RigBundle* bundle, const BundleOptions& options = {});

/// Reprojection error (pixels) of one observation under the bundle's current estimate.
double ReprojectionError(const RigBundle& bundle, const BundleObservation& observation);

}  // namespace tcap
