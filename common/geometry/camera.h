#pragma once
/// @file A calibrated pinhole camera with OpenCV-model lens distortion.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/geometry/ray.h"

namespace tcap {

/// A calibrated camera: intrinsics `K` (pixels), OpenCV distortion coefficients
/// (k1, k2, p1, p2[, k3]), the rigid transform `cam_from_world` (X_cam = R X_world + t,
/// metres) and the image size. Immutable after construction; the constructor checks
/// that R is a rotation and K is a valid upper-triangular intrinsic matrix.
class Camera {
 public:
  /// @throws std::invalid_argument naming the camera and the offending field.
  Camera(std::string name, const Eigen::Matrix3d& K, const Eigen::Matrix<double, 3, 4>& cam_from_world,
         int width, int height, std::vector<double> distortion = {});

  const std::string& name() const { return name_; }
  const Eigen::Matrix3d& K() const { return K_; }
  const Eigen::Matrix3d& R() const { return R_; }  ///< rotation of cam_from_world
  const Eigen::Vector3d& t() const { return t_; }  ///< translation of cam_from_world
  Eigen::Matrix<double, 3, 4> cam_from_world() const;
  const std::vector<double>& distortion() const { return distortion_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Camera centre in the world frame, -R^T t.
  const Eigen::Vector3d& center() const { return center_; }
  /// P = K [R | t], for points in undistorted pixel coordinates.
  const Eigen::Matrix<double, 3, 4>& projection() const { return P_; }

  /// Depth of a world point along the optical axis (metres; negative behind the camera).
  double Depth(const Eigen::Vector3d& world_point) const;
  /// Projects a world point to a (distorted) pixel. Returns false when the point is
  /// behind the camera (depth <= 1 mm); `pixel` is then left unchanged.
  bool Project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel) const;
  /// Project() plus d pixel / d world_point (2 x 3). The lens part of the derivative is
  /// taken by central differences on the normalised image plane (exact for no distortion).
  bool Project(const Eigen::Vector3d& world_point, Eigen::Vector2d* pixel, Eigen::Matrix<double, 2, 3>* jacobian) const;
  /// Removes lens distortion from a measured pixel (iterative inverse of the model).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& pixel) const;
  /// The world ray through a measured pixel (distortion removed).
  Ray BackProject(const Eigen::Vector2d& pixel) const;
  /// True when the pixel lies inside the image.
  bool InImage(const Eigen::Vector2d& pixel) const;

 private:
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;

  std::string name_;
  Eigen::Matrix3d K_, K_inv_, R_;
  Eigen::Vector3d t_, center_;
  Eigen::Matrix<double, 3, 4> P_;
  int width_, height_;
  std::vector<double> distortion_;
};

/// The cam_from_world pose of a camera at `center` looking at `target`, with world z up:
/// image x to the right and image y downwards.
/// @throws std::invalid_argument when the view direction is (nearly) vertical.
Eigen::Matrix<double, 3, 4> CamFromWorldLookingAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target);

/// Fundamental matrix F with x_b^T F x_a = 0 for undistorted pixels x_a in `a`, x_b in `b`.
Eigen::Matrix3d FundamentalMatrix(const Camera& a, const Camera& b);

/// Symmetric epipolar distance (pixels): the mean of the distance of x_b to the epipolar
/// line of x_a and of x_a to the line of x_b. Inputs are undistorted pixels.
double SymmetricEpipolarDistance(const Eigen::Matrix3d& F_b_from_a, const Eigen::Vector2d& x_a,
                                 const Eigen::Vector2d& x_b);

}  // namespace tcap
