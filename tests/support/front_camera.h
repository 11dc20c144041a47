#pragma once
// A camera at the world origin looking along +z (world = camera frame), focal `f`, the
// principal point at the image centre: (x, y, z) projects to (w/2 + f x / z, h/2 + f y / z).
// For hand-made geometry with known answers.

#include "common/geometry/camera.h"

namespace tcap::testing {

inline Camera FrontCamera(double f = 1000.0, int width = 1000, int height = 800) {
  Eigen::Matrix3d K;
  K << f, 0, width / 2.0, 0, f, height / 2.0, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  return Camera("front", K, pose, width, height);
}

}  // namespace tcap::testing
