#pragma once
/// @file Bundle adjustment of a rig's camera poses and the 3D points they share (Triggs et
/// al., "Bundle Adjustment - A Modern Synthesis", 2000), in Ceres with a robust loss;
/// intrinsics are fixed, so observations are undistorted normalised image coordinates.
/// Points are free (people's keypoints) or rigidly attached to an object whose pose is
/// estimated (a calibration board's corners in one capture).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// One point seen by one camera: normalised, undistorted coordinates (K^-1 x) and the
/// camera's focal lengths, which turn the residual into pixels.
struct BundleObservation {
  int camera = 0;
  int point = 0;
  Eigen::Vector2d normalized = Eigen::Vector2d::Zero();
  Eigen::Vector2d focal = Eigen::Vector2d::Ones();
};

/// A point of a rigid object: point = R_object * local + t_object.
struct RigidPoint {
  int object = 0;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
};

/// The unknowns and their observations. Poses are cam_from_world (X_cam = R X + t); object
/// poses world_from_object.
struct RigBundle {
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<Eigen::Vector3d> translations;
  std::vector<Eigen::Vector3d> points;
  std::vector<BundleObservation> observations;
  std::vector<Eigen::Matrix3d> object_rotations;
  std::vector<Eigen::Vector3d> object_translations;
  /// Empty: every point is free. Otherwise one per point: its object, or nullopt for a free
  /// point; a rigid point's entry in `points` is recomputed from its object's pose.
  std::vector<std::optional<RigidPoint>> rigid;
  /// Per camera, the factor its focal length (fx and fy together) is off by: the projection
  /// is scale * x / z. Empty: all 1 (AdjustBundle fills it); estimated with refine_focal.
  std::vector<double> focal_scales;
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
  /// Estimate every camera's focal-length factor (RigBundle::focal_scales) with the poses;
  /// the principal point and the distortion stay as given.
  bool refine_focal = false;
};

/// Refines every camera pose but the fixed one, every free point and every object pose, in
/// place; returns each observation's reprojection error (pixels) after the adjustment.
/// @throws std::invalid_argument for an observation indexing a missing camera or point, or
///         a rigid point a missing object.
std::vector<double> AdjustBundle(RigBundle* bundle, const BundleOptions& options = {});

/// Per camera: the RMS of `errors` (one per observation of `bundle`, pixels) and how many
/// observations it has.
void PerCameraReprojection(const RigBundle& bundle, const std::vector<double>& errors, std::vector<double>* rms_px,
                           std::vector<int>* observations);

/// `cameras` with fx and fy multiplied by the bundle's focal_scales (unchanged where empty).
std::vector<Camera> WithFocalScales(const std::vector<Camera>& cameras, const RigBundle& bundle);

/// Reprojection error (pixels) of one observation under the bundle's current estimate.
double ReprojectionError(const RigBundle& bundle, const BundleObservation& observation);

}  // namespace tcap
