#include "synthetic/rig.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

std::vector<Camera> MakeCircularRig(const CircularRigOptions& o) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Camera> cameras;
  cameras.reserve(o.camera_count);
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = K(1, 1) = o.focal_px;
  K(0, 2) = 0.5 * (o.image_width - 1);
  K(1, 2) = 0.5 * (o.image_height - 1);
  std::vector<double> distortion;
  if (o.k1 != 0.0) distortion = {o.k1, 0.0, 0.0, 0.0};
  for (int i = 0; i < o.camera_count; ++i) {
    const double angle = 2.0 * kPi * i / o.camera_count;
    const Eigen::Vector3d center(o.radius * std::cos(angle), o.radius * std::sin(angle), o.height);
    const Eigen::Matrix<double, 3, 4> cam_from_world = CamFromWorldLookingAt(center, o.look_at);
    cameras.emplace_back(std::to_string(i), K, cam_from_world, o.image_width, o.image_height, distortion);
  }
  return cameras;
}

}  // namespace tcap
