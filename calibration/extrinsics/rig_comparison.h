#pragma once
/// @file How far a calibrated rig is from a reference one (a marker system's, the dataset's):
/// the similarity aligning the camera centres (Umeyama, PAMI 1991), then each camera's
/// rotation and centre error in the reference's frame.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Errors of `estimate` against `reference`, per camera in rig order.
struct RigComparison {
  double scale = 1.0;                    ///< reference units per estimate unit
  std::vector<double> rotation_deg;      ///< angle between the aligned and the reference rotation
  std::vector<double> centre_m;          ///< distance between the aligned and the reference centre
};

/// Aligns `estimate` to `reference` by the similarity that best maps the camera centres
/// (least squares) and measures each camera.
/// @throws std::invalid_argument for rigs of different sizes or fewer than 3 cameras.
RigComparison CompareRigs(const std::vector<Camera>& estimate, const std::vector<Camera>& reference);

/// `rig` moved into a new world, X_new = scale * rotation * X + translation: every camera sees
/// the same image, its cam_from_world now in the new world's frame and units.
std::vector<Camera> MoveRig(const std::vector<Camera>& rig, double scale, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& translation);

/// `rig` scaled about its world origin so that the centres of cameras `a` and `b` (by name)
/// lie `metres` apart: metric scale from a distance measured on the rig (a tape between two
/// cameras), where the people's height is not known well enough. Returns the scale applied
/// in *scale when given.
/// @throws std::invalid_argument for an unknown camera name, metres <= 0, or coincident centres.
std::vector<Camera> ScaleRigToDistance(const std::vector<Camera>& rig, const std::string& a, const std::string& b,
                                       double metres, double* scale = nullptr);

/// `estimate` moved into `reference`'s world by that similarity (its scale included): a new
/// calibration that keeps an earlier one's world frame and units.
/// @throws std::invalid_argument as CompareRigs.
std::vector<Camera> AlignRig(const std::vector<Camera>& estimate, const std::vector<Camera>& reference);

}  // namespace tcap
