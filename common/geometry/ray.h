#pragma once
/// @file Rays in the world frame and the distances the association graph is built on.

#include <Eigen/Core>

namespace tcap {

/// A half-line from a camera centre through a pixel, in world coordinates (metres).
/// `direction` is unit length. Distances below treat the ray as a full line, as the
/// 4D association graph does (Zhang et al., CVPR 2020, Sec. 3.1).
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// Shortest distance between the lines through two rays (metres). Parallel lines give
/// the distance from one origin to the other line.
double RayRayDistance(const Ray& a, const Ray& b);

/// Distance from a world point to the line through a ray (metres).
double PointRayDistance(const Eigen::Vector3d& point, const Ray& ray);

/// Midpoint of the shortest segment between two rays' lines: a cheap two-view
/// triangulation used to seed association hypotheses.
Eigen::Vector3d RayRayMidpoint(const Ray& a, const Ray& b);

}  // namespace tcap
