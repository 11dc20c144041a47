#include "calibration/extrinsics/rig_comparison.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

namespace {

/// reference_from_estimate, x_ref = s R x_est + t, from the camera centres (Umeyama).
Eigen::Matrix4d Similarity(const std::vector<Camera>& estimate, const std::vector<Camera>& reference) {
  if (estimate.size() != reference.size() || estimate.size() < 3)
    throw std::invalid_argument("comparing rigs needs two rigs of the same 3 or more cameras (got " +
                                std::to_string(estimate.size()) + " and " + std::to_string(reference.size()) + ")");
  const int n = static_cast<int>(estimate.size());
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for (int c = 0; c < n; ++c) from.col(c) = estimate[c].center(), to.col(c) = reference[c].center();
  return Eigen::umeyama(from, to, true);
}

}  // namespace

std::vector<Camera> MoveRig(const std::vector<Camera>& rig, double scale, const Eigen::Matrix3d& rotation,
                            const Eigen::Vector3d& translation) {
  std::vector<Camera> out;
  for (const Camera& c : rig) {
    // X_cam' = s X_cam = (R_c R^T) X_new + (s t_c - R_c R^T t).
    Eigen::Matrix<double, 3, 4> Rt;
    const Eigen::Matrix3d Rc = c.R() * rotation.transpose();
    Rt << Rc, scale * c.t() - Rc * translation;
    out.emplace_back(c.name(), c.K(), Rt, c.width(), c.height(), c.distortion());
  }
  return out;
}

std::vector<Camera> ScaleRigToDistance(const std::vector<Camera>& rig, const std::string& a, const std::string& b,
                                       double metres, double* scale) {
  const auto centre = [&](const std::string& name) {
    for (const Camera& c : rig)
      if (c.name() == name) return c.center();
    throw std::invalid_argument("camera \"" + name + "\" is not in the rig (the distance names two of its cameras)");
  };
  if (!(metres > 0)) throw std::invalid_argument("the distance between the cameras must be > 0 metres");
  const double now = (centre(a) - centre(b)).norm();
  if (now < 1e-9) throw std::invalid_argument("cameras \"" + a + "\" and \"" + b + "\" are at the same place");
  const double s = metres / now;
  if (scale) *scale = s;
  return MoveRig(rig, s, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
}

std::vector<Camera> AlignRig(const std::vector<Camera>& estimate, const std::vector<Camera>& reference) {
  const Eigen::Matrix4d T = Similarity(estimate, reference);
  const double s = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  return MoveRig(estimate, s, T.topLeftCorner<3, 3>() / s, T.topRightCorner<3, 1>());
}

RigComparison CompareRigs(const std::vector<Camera>& estimate, const std::vector<Camera>& reference) {
  const std::vector<Camera> aligned = AlignRig(estimate, reference);
  RigComparison result;
  result.scale = std::cbrt(Similarity(estimate, reference).topLeftCorner<3, 3>().determinant());
  for (size_t c = 0; c < aligned.size(); ++c) {
    result.centre_m.push_back((aligned[c].center() - reference[c].center()).norm());
    result.rotation_deg.push_back(Eigen::AngleAxisd(reference[c].R() * aligned[c].R().transpose()).angle() * 180.0 / M_PI);
  }
  return result;
}

}  // namespace tcap
