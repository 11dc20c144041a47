#pragma once
/// @file A synthetic camera rig: cameras evenly spaced on a horizontal circle, all aimed
/// at one point above the circle's centre (the usual studio layout of multi-person
/// capture rigs).

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Geometry and intrinsics of a circular rig.
struct CircularRigOptions {
  int camera_count = 5;        ///< cameras, named "0", "1", ...; camera i sits at angle 2 pi i / count from +x
  double radius = 4.0;         ///< circle radius (m), centred on the world origin
  double height = 2.5;         ///< camera centre height above the floor (m)
  Eigen::Vector3d look_at = Eigen::Vector3d(0, 0, 1.0);  ///< point every optical axis passes through
  int image_width = 1032;      ///< pixels
  int image_height = 776;      ///< pixels
  double focal_px = 1000.0;    ///< fx = fy (pixels); principal point at the image centre
  double k1 = 0.0;             ///< radial distortion (OpenCV k1) of every camera; 0 = ideal pinhole
};

/// Builds the rig. Image y points down and x to the right of the viewing direction
/// (OpenCV convention), with world z up.
/// @throws std::invalid_argument when a camera would look straight up or down, or for
/// an invalid camera (see Camera).
std::vector<Camera> MakeCircularRig(const CircularRigOptions& options);

}  // namespace tcap
