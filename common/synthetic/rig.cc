#include "common/synthetic/rig.h"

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
    const Eigen::Vector3d forward = (o.look_at - center).normalized();
    // Right = forward x up and down = forward x right give a right-handed camera frame
    // with image x to the right and image y downwards.
    const Eigen::Vector3d right_raw = forward.cross(Eigen::Vector3d::UnitZ());
    if (right_raw.norm() < 1e-6)
      throw std::invalid_argument("MakeCircularRig: a camera would look straight up or down");
    const Eigen::Vector3d right = right_raw.normalized();
    const Eigen::Vector3d down = forward.cross(right);
    Eigen::Matrix3d R;
    R.row(0) = right.transpose();
    R.row(1) = down.transpose();
    R.row(2) = forward.transpose();
    Eigen::Matrix<double, 3, 4> cam_from_world;
    cam_from_world << R, -R * center;
    cameras.emplace_back(std::to_string(i), K, cam_from_world, o.image_width, o.image_height, distortion);
  }
  return cameras;
}

}  // namespace tcap
