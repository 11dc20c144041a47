#include "common/geometry/camera.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace tcap {
namespace {

void Require(bool ok, const std::string& camera, const std::string& what) {
  if (!ok) throw std::invalid_argument("camera '" + camera + "': " + what);
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

Camera::Camera(std::string name, const Eigen::Matrix3d& K, const Eigen::Matrix<double, 3, 4>& cam_from_world,
               int width, int height, std::vector<double> distortion)
    : name_(std::move(name)), K_(K), width_(width), height_(height), distortion_(std::move(distortion)) {
  Require(K_.allFinite() && cam_from_world.allFinite(), name_, "K and cam_from_world must be finite");
  Require(K_(0, 0) > 0 && K_(1, 1) > 0, name_, "K focal lengths (fx, fy) must be positive");
  Require(std::abs(K_(1, 0)) < 1e-9 && std::abs(K_(2, 0)) < 1e-9 && std::abs(K_(2, 1)) < 1e-9 &&
              std::abs(K_(2, 2) - 1.0) < 1e-6,
          name_, "K must be upper triangular with K[2][2] = 1");
  Require(width_ > 0 && height_ > 0, name_, "image size must be positive");
  Require(distortion_.size() == 0 || distortion_.size() == 4 || distortion_.size() == 5 ||
              distortion_.size() == 8,
          name_, "distortion must have 0, 4, 5 or 8 coefficients (OpenCV model)");
  for (double d : distortion_) Require(std::isfinite(d), name_, "distortion coefficients must be finite");
  R_ = cam_from_world.leftCols<3>();
  t_ = cam_from_world.col(3);
  Require((R_ * R_.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-3 && R_.determinant() > 0, name_,
          "the rotation of cam_from_world (RT) must be orthonormal with det +1");
  K_inv_ = K_.inverse();
  center_ = -R_.transpose() * t_;
  P_ = K_ * cam_from_world;
}

Eigen::Matrix<double, 3, 4> Camera::cam_from_world() const {
  Eigen::Matrix<double, 3, 4> m;
  m << R_, t_;
  return m;
}

double Camera::Depth(const Eigen::Vector3d& world_point) const { return R_.row(2).dot(world_point) + t_.z(); }

Eigen::Vector2d Camera::Distort(const Eigen::Vector2d& n) const {
  if (distortion_.empty()) return n;
  const double k1 = distortion_[0], k2 = distortion_[1], p1 = distortion_[2], p2 = distortion_[3];
  const double k3 = distortion_.size() > 4 ? distortion_[4] : 0.0;
  const double x = n.x(), y = n.y(), r2 = x * x + y * y;
  double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  if (distortion_.size() == 8) {
    radial /= 1 + r2 * (distortion_[5] + r2 * (distortion_[6] + r2 * distortion_[7]));
  }
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

bool Camera::Project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel) const {
  const Eigen::Vector3d c = R_ * world_point + t_;
  if (c.z() <= 1e-3) return false;
  const Eigen::Vector2d d = Distort(c.head<2>() / c.z());
  *pixel = (K_ * d.homogeneous()).head<2>();
  return true;
}

bool Camera::Project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel,
                     Eigen::Matrix<double, 2, 3>* jacobian) const {
  const Eigen::Vector3d c = R_ * world_point + t_;
  if (c.z() <= 1e-3) return false;
  const Eigen::Vector2d n = c.head<2>() / c.z();
  *pixel = (K_ * Distort(n).homogeneous()).head<2>();
  Eigen::Matrix<double, 2, 3> normalized_from_cam;
  normalized_from_cam << 1.0 / c.z(), 0, -n.x() / c.z(), 0, 1.0 / c.z(), -n.y() / c.z();
  Eigen::Matrix2d lens = Eigen::Matrix2d::Identity();
  if (!distortion_.empty()) {
    const double h = 1e-7;
    for (int a = 0; a < 2; ++a) {
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      step(a) = h;
      lens.col(a) = (Distort(n + step) - Distort(n - step)) / (2 * h);
    }
  }
  *jacobian = K_.topLeftCorner<2, 2>() * lens * normalized_from_cam * R_;
  return true;
}

Eigen::Vector2d Camera::Undistort(const Eigen::Vector2d& pixel) const {
  if (distortion_.empty()) return pixel;
  const Eigen::Vector2d distorted = (K_inv_ * pixel.homogeneous()).head<2>();
  // Fixed-point iteration n <- n - (D(n) - distorted): converges for the mild lens
  // distortion of calibrated rigs in a handful of steps.
  Eigen::Vector2d n = distorted;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d step = Distort(n) - distorted;
    n -= step;
    if (step.squaredNorm() < 1e-20) break;
  }
  return (K_ * n.homogeneous()).head<2>();
}

Ray Camera::BackProject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d ideal = Undistort(pixel);
  Ray ray;
  ray.origin = center_;
  ray.direction = (R_.transpose() * (K_inv_ * ideal.homogeneous())).normalized();
  return ray;
}

bool Camera::InImage(const Eigen::Vector2d& p) const {
  return p.x() >= 0 && p.y() >= 0 && p.x() <= width_ - 1 && p.y() <= height_ - 1;
}

Eigen::Matrix<double, 3, 4> CamFromWorldLookingAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - center).normalized();
  // right = forward x up and down = forward x right: a right-handed camera frame.
  const Eigen::Vector3d right_raw = forward.cross(Eigen::Vector3d::UnitZ());
  if (!(right_raw.norm() >= 1e-6))
    throw std::invalid_argument("CamFromWorldLookingAt: the camera would look straight up or down");
  const Eigen::Vector3d right = right_raw.normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d R;
  R.row(0) = right.transpose();
  R.row(1) = down.transpose();
  R.row(2) = forward.transpose();
  Eigen::Matrix<double, 3, 4> cam_from_world;
  cam_from_world << R, -R * center;
  return cam_from_world;
}

Eigen::Matrix3d FundamentalMatrix(const Camera& a, const Camera& b) {
  // Relative pose b_from_a, then F = K_b^-T [t]x R K_a^-1.
  const Eigen::Matrix3d R = b.R() * a.R().transpose();
  const Eigen::Vector3d t = b.t() - R * a.t();
  return b.K().inverse().transpose() * Skew(t) * R * a.K().inverse();
}

double SymmetricEpipolarDistance(const Eigen::Matrix3d& F, const Eigen::Vector2d& x_a, const Eigen::Vector2d& x_b) {
  const Eigen::Vector3d line_b = F * x_a.homogeneous();
  const Eigen::Vector3d line_a = F.transpose() * x_b.homogeneous();
  const double residual = std::abs(x_b.homogeneous().dot(line_b));
  const double db = residual / std::max(1e-12, line_b.head<2>().norm());
  const double da = residual / std::max(1e-12, line_a.head<2>().norm());
  return 0.5 * (da + db);
}

}  // namespace tcap
