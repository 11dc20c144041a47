#include "calibration/extrinsics/rig_bundle_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Geometry>
#include <stdexcept>

namespace tcap {
namespace {

/// Pixel residual of a point seen by a camera: focal * (projected - measured), with the
/// pose as angle-axis and translation.
struct ReprojectionCost {
  Eigen::Vector2d measured, focal;

  template <typename T>
  bool operator()(const T* angle_axis, const T* translation, const T* point, T* residual) const {
    T p[3];
    ceres::AngleAxisRotatePoint(angle_axis, point, p);
    for (int i = 0; i < 3; ++i) p[i] += translation[i];
    // A point behind the camera costs a huge residual instead of failing the evaluation, so
    // the solver simply refuses the step (and Ceres logs no warning for it).
    if (p[2] < T(1e-3)) p[2] = T(1e-3);
    residual[0] = T(focal.x()) * (p[0] / p[2] - T(measured.x()));
    residual[1] = T(focal.y()) * (p[1] / p[2] - T(measured.y()));
    return true;
  }
};

}  // namespace

double ReprojectionError(const RigBundle& bundle, const BundleObservation& o) {
  const Eigen::Vector3d p = bundle.rotations[o.camera] * bundle.points[o.point] + bundle.translations[o.camera];
  if (p.z() <= 1e-6) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d d = p.head<2>() / p.z() - o.normalized;
  return std::hypot(o.focal.x() * d.x(), o.focal.y() * d.y());
}

std::vector<double> AdjustBundle(RigBundle* bundle, const BundleOptions& options) {
  const size_t cameras = bundle->rotations.size();
  std::vector<Eigen::Vector3d> angle_axis(cameras);
  for (size_t c = 0; c < cameras; ++c) {
    const Eigen::AngleAxisd aa(bundle->rotations[c]);
    angle_axis[c] = aa.angle() * aa.axis();
  }
  ceres::Problem problem;
  for (const BundleObservation& o : bundle->observations) {
    if (o.camera < 0 || o.camera >= static_cast<int>(cameras) || o.point < 0 ||
        o.point >= static_cast<int>(bundle->points.size()))
      throw std::invalid_argument("AdjustBundle: an observation indexes a missing camera or point");
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 3, 3, 3>(new ReprojectionCost{o.normalized, o.focal});
    problem.AddResidualBlock(cost, new ceres::HuberLoss(options.loss_px), angle_axis[o.camera].data(),
                             bundle->translations[o.camera].data(), bundle->points[o.point].data());
  }
  if (options.fixed_camera >= 0 && options.fixed_camera < static_cast<int>(cameras) &&
      problem.HasParameterBlock(angle_axis[options.fixed_camera].data())) {
    problem.SetParameterBlockConstant(angle_axis[options.fixed_camera].data());
    problem.SetParameterBlockConstant(bundle->translations[options.fixed_camera].data());
  }
  if (options.fixed_baseline_camera >= 0 && options.fixed_baseline_camera < static_cast<int>(cameras) &&
      options.fixed_baseline_camera != options.fixed_camera &&
      problem.HasParameterBlock(bundle->translations[options.fixed_baseline_camera].data()) &&
      bundle->translations[options.fixed_baseline_camera].norm() > 0)
    problem.SetManifold(bundle->translations[options.fixed_baseline_camera].data(), new ceres::SphereManifold<3>());
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;  // a rig has few cameras: the reduced camera system is small
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = 2;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  for (size_t c = 0; c < cameras; ++c) {
    const double angle = angle_axis[c].norm();
    bundle->rotations[c] = angle > 0 ? Eigen::AngleAxisd(angle, angle_axis[c] / angle).toRotationMatrix()
                                     : Eigen::Matrix3d::Identity();
  }
  std::vector<double> errors;
  for (const BundleObservation& o : bundle->observations) errors.push_back(ReprojectionError(*bundle, o));
  return errors;
}

}  // namespace tcap
