#include "calibration/extrinsics/rig_bundle_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

/// Pixel residual of a world point seen by a camera: focal * (scale * projected - measured),
/// with the pose as angle-axis and translation and `scale` the camera's focal-length factor.
template <typename T>
void PixelResidual(const Eigen::Vector2d& measured, const Eigen::Vector2d& focal, const T* angle_axis,
                   const T* translation, const T* scale, const T* point, T* residual) {
  T p[3];
  ceres::AngleAxisRotatePoint(angle_axis, point, p);
  for (int i = 0; i < 3; ++i) p[i] += translation[i];
  // A point behind the camera costs a huge residual instead of failing the evaluation, so
  // the solver simply refuses the step (and Ceres logs no warning for it).
  if (p[2] < T(1e-3)) p[2] = T(1e-3);
  residual[0] = T(focal.x()) * (scale[0] * p[0] / p[2] - T(measured.x()));
  residual[1] = T(focal.y()) * (scale[0] * p[1] / p[2] - T(measured.y()));
}

/// A free point.
struct ReprojectionCost {
  Eigen::Vector2d measured, focal;

  template <typename T>
  bool operator()(const T* angle_axis, const T* translation, const T* scale, const T* point, T* residual) const {
    PixelResidual(measured, focal, angle_axis, translation, scale, point, residual);
    return true;
  }
};

/// A point of a rigid object: its world position from the object's pose.
struct RigidReprojectionCost {
  Eigen::Vector2d measured, focal;
  Eigen::Vector3d local;

  template <typename T>
  bool operator()(const T* angle_axis, const T* translation, const T* scale, const T* object_angle_axis,
                  const T* object_translation, T* residual) const {
    const T local_t[3] = {T(local.x()), T(local.y()), T(local.z())};
    T world[3];
    ceres::AngleAxisRotatePoint(object_angle_axis, local_t, world);
    for (int i = 0; i < 3; ++i) world[i] += object_translation[i];
    PixelResidual(measured, focal, angle_axis, translation, scale, world, residual);
    return true;
  }
};

std::vector<Eigen::Vector3d> AngleAxes(const std::vector<Eigen::Matrix3d>& rotations) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Matrix3d& R : rotations) {
    const Eigen::AngleAxisd aa(R);
    out.push_back(aa.angle() * aa.axis());
  }
  return out;
}

Eigen::Matrix3d Rotation(const Eigen::Vector3d& angle_axis) {
  const double angle = angle_axis.norm();
  return angle > 0 ? Eigen::AngleAxisd(angle, angle_axis / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

/// One residual block per observation, free or rigid.
void AddObservations(RigBundle* bundle, std::vector<Eigen::Vector3d>* angle_axis,
                     std::vector<Eigen::Vector3d>* object_angle_axis, double loss_px, ceres::Problem* problem) {
  const int cameras = static_cast<int>(bundle->rotations.size());
  for (const BundleObservation& o : bundle->observations) {
    if (o.camera < 0 || o.camera >= cameras || o.point < 0 || o.point >= static_cast<int>(bundle->points.size()))
      throw std::invalid_argument("AdjustBundle: an observation indexes a missing camera or point");
    const std::optional<RigidPoint>* rigid = bundle->rigid.empty() ? nullptr : &bundle->rigid.at(o.point);
    if (rigid && rigid->has_value()) {
      const int object = (*rigid)->object;
      if (object < 0 || object >= static_cast<int>(object_angle_axis->size()))
        throw std::invalid_argument("AdjustBundle: a rigid point indexes a missing object");
      auto* cost = new ceres::AutoDiffCostFunction<RigidReprojectionCost, 2, 3, 3, 1, 3, 3>(
          new RigidReprojectionCost{o.normalized, o.focal, (*rigid)->local});
      problem->AddResidualBlock(cost, new ceres::HuberLoss(loss_px), (*angle_axis)[o.camera].data(),
                                bundle->translations[o.camera].data(), &bundle->focal_scales[o.camera],
                                (*object_angle_axis)[object].data(),
                                bundle->object_translations[object].data());
    } else {
      auto* cost =
          new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 3, 3, 1, 3>(new ReprojectionCost{o.normalized, o.focal});
      problem->AddResidualBlock(cost, new ceres::HuberLoss(loss_px), (*angle_axis)[o.camera].data(),
                                bundle->translations[o.camera].data(), &bundle->focal_scales[o.camera],
                                bundle->points[o.point].data());
    }
  }
}

}  // namespace

void PerCameraReprojection(const RigBundle& bundle, const std::vector<double>& errors, std::vector<double>* rms_px,
                           std::vector<int>* observations) {
  const size_t n = bundle.rotations.size();
  std::vector<double> sum(n, 0.0);
  observations->assign(n, 0);
  for (size_t i = 0; i < errors.size(); ++i) {
    sum[bundle.observations[i].camera] += errors[i] * errors[i];
    ++(*observations)[bundle.observations[i].camera];
  }
  rms_px->assign(n, 0.0);
  for (size_t c = 0; c < n; ++c)
    if ((*observations)[c] > 0) (*rms_px)[c] = std::sqrt(sum[c] / (*observations)[c]);
}

std::vector<Camera> WithFocalScales(const std::vector<Camera>& cameras, const RigBundle& bundle) {
  std::vector<Camera> out;
  for (size_t c = 0; c < cameras.size(); ++c) {
    Eigen::Matrix3d K = cameras[c].K();
    if (c < bundle.focal_scales.size()) {
      K(0, 0) *= bundle.focal_scales[c];
      K(1, 1) *= bundle.focal_scales[c];
    }
    out.emplace_back(cameras[c].name(), K, cameras[c].cam_from_world(), cameras[c].width(), cameras[c].height(),
                     cameras[c].distortion());
  }
  return out;
}

double ReprojectionError(const RigBundle& bundle, const BundleObservation& o) {
  const Eigen::Vector3d p = bundle.rotations[o.camera] * bundle.points[o.point] + bundle.translations[o.camera];
  if (p.z() <= 1e-6) return std::numeric_limits<double>::infinity();
  const double scale = bundle.focal_scales.empty() ? 1.0 : bundle.focal_scales[o.camera];
  const Eigen::Vector2d d = scale * p.head<2>() / p.z() - o.normalized;
  return std::hypot(o.focal.x() * d.x(), o.focal.y() * d.y());
}

std::vector<double> AdjustBundle(RigBundle* bundle, const BundleOptions& options) {
  const size_t cameras = bundle->rotations.size();
  if (!bundle->rigid.empty() && bundle->rigid.size() != bundle->points.size())
    throw std::invalid_argument("AdjustBundle: rigid must be empty or hold one entry per point");
  if (bundle->object_rotations.size() != bundle->object_translations.size())
    throw std::invalid_argument("AdjustBundle: object rotations and translations differ in number");
  std::vector<Eigen::Vector3d> angle_axis = AngleAxes(bundle->rotations);
  std::vector<Eigen::Vector3d> object_angle_axis = AngleAxes(bundle->object_rotations);
  if (bundle->focal_scales.size() != cameras) bundle->focal_scales.assign(cameras, 1.0);
  ceres::Problem problem;
  AddObservations(bundle, &angle_axis, &object_angle_axis, options.loss_px, &problem);
  for (double& scale : bundle->focal_scales) {
    if (!problem.HasParameterBlock(&scale)) continue;
    if (!options.refine_focal) {
      problem.SetParameterBlockConstant(&scale);
      continue;
    }
    // A focal length off by more than a factor of two is a wrong camera, not a refinement.
    problem.SetParameterLowerBound(&scale, 0, 0.5);
    problem.SetParameterUpperBound(&scale, 0, 2.0);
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
  for (size_t c = 0; c < cameras; ++c) bundle->rotations[c] = Rotation(angle_axis[c]);
  for (size_t k = 0; k < object_angle_axis.size(); ++k) bundle->object_rotations[k] = Rotation(object_angle_axis[k]);
  for (size_t p = 0; p < bundle->rigid.size(); ++p)
    if (const auto& r = bundle->rigid[p])
      bundle->points[p] = bundle->object_rotations[r->object] * r->local + bundle->object_translations[r->object];
  std::vector<double> errors;
  for (const BundleObservation& o : bundle->observations) errors.push_back(ReprojectionError(*bundle, o));
  return errors;
}

}  // namespace tcap
