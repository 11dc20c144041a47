#include "calibration/extrinsics/rig_comparison.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace tcap {

RigComparison CompareRigs(const std::vector<Camera>& estimate, const std::vector<Camera>& reference) {
  if (estimate.size() != reference.size() || estimate.size() < 3)
    throw std::invalid_argument("CompareRigs: two rigs of the same 3 or more cameras are needed");
  const int n = static_cast<int>(estimate.size());
  Eigen::Matrix3Xd from(3, n), to(3, n);
  for (int c = 0; c < n; ++c) from.col(c) = estimate[c].center(), to.col(c) = reference[c].center();
  // reference_from_estimate: x_ref = s R x_est + t.
  const Eigen::Matrix4d T = Eigen::umeyama(from, to, true);
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  RigComparison result;
  result.scale = std::cbrt(sR.determinant());
  const Eigen::Matrix3d R = sR / result.scale;
  for (int c = 0; c < n; ++c) {
    const Eigen::Vector3d centre = sR * estimate[c].center() + T.topRightCorner<3, 1>();
    result.centre_m.push_back((centre - reference[c].center()).norm());
    // The estimate's cam_from_world in the reference frame is R_est R^T.
    const Eigen::Matrix3d aligned = estimate[c].R() * R.transpose();
    result.rotation_deg.push_back(Eigen::AngleAxisd(reference[c].R() * aligned.transpose()).angle() * 180.0 / M_PI);
  }
  return result;
}

}  // namespace tcap
