#include "common/geometry/ray.h"

#include <Eigen/Geometry>
#include <cmath>

namespace tcap {

double PointRayDistance(const Eigen::Vector3d& point, const Ray& ray) {
  return (point - ray.origin).cross(ray.direction).norm();
}

double RayRayDistance(const Ray& a, const Ray& b) {
  const Eigen::Vector3d n = a.direction.cross(b.direction);
  const double n_norm = n.norm();
  if (n_norm < 1e-9) return PointRayDistance(b.origin, a);
  return std::abs((b.origin - a.origin).dot(n)) / n_norm;
}

Eigen::Vector3d RayRayMidpoint(const Ray& a, const Ray& b) {
  // Closest points a.o + s a.d and b.o + u b.d (unit directions).
  const Eigen::Vector3d w = a.origin - b.origin;
  const double c = a.direction.dot(b.direction);
  const double d = a.direction.dot(w);
  const double e = b.direction.dot(w);
  const double denom = 1.0 - c * c;
  if (denom < 1e-12) return 0.5 * (a.origin + b.origin);
  const double s = (c * e - d) / denom;
  const double u = (e - c * d) / denom;
  return 0.5 * (a.origin + s * a.direction + b.origin + u * b.direction);
}

}  // namespace tcap
