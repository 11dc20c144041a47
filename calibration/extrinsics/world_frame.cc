#include "calibration/extrinsics/world_frame.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <stdexcept>

namespace tcap {
namespace {

constexpr int kNose = 0, kNeck = 1, kMidHip = 8, kRAnkle = 11, kLAnkle = 14;
// Body proportions of a standing adult as fractions of stature (Drillis & Contini, 1966):
// the nose about 0.91 above the floor, the ankle joint 0.039.
constexpr double kNoseAboveAnkles = 0.91 - 0.039;
constexpr double kAnkleHeight = 0.039;

double Percentile(std::vector<double> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

/// Per person in each frame, its joints triangulated.
std::map<std::pair<int, int>, std::map<int, Eigen::Vector3d>> ByPerson(const std::vector<FramePoint>& points) {
  std::map<std::pair<int, int>, std::map<int, Eigen::Vector3d>> people;
  for (const FramePoint& p : points) people[{p.frame, p.person}][p.joint] = p.position;
  return people;
}

}  // namespace

WorldFrame WorldFrameFromPeople(const std::vector<FramePoint>& points, double person_height,
                                const Eigen::Vector3d& forward) {
  const auto people = ByPerson(points);
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& [person, joints] : people) {
    const auto neck = joints.find(kNeck), hip = joints.find(kMidHip);
    if (neck != joints.end() && hip != joints.end()) up += (neck->second - hip->second).normalized();
  }
  if (up.norm() < 1e-9)
    throw std::invalid_argument("no frame shows a person's neck and mid-hip in two cameras: film people whole");
  up.normalize();
  std::vector<double> nose_heights;
  for (const auto& [person, joints] : people) {
    const auto nose = joints.find(kNose), r = joints.find(kRAnkle), l = joints.find(kLAnkle);
    if (nose == joints.end() || (r == joints.end() && l == joints.end())) continue;
    const Eigen::Vector3d ankle = r == joints.end()   ? l->second
                                  : l == joints.end() ? r->second
                                                      : Eigen::Vector3d(0.5 * (r->second + l->second));
    nose_heights.push_back(up.dot(nose->second - ankle));
  }
  if (nose_heights.empty())
    throw std::invalid_argument("no frame shows a person's nose and an ankle in two cameras: film people whole");
  WorldFrame w;
  w.scale = kNoseAboveAnkles * person_height / Percentile(nose_heights, 0.9);
  // Rotation: up -> z, forward (on the floor) -> x.
  Eigen::Vector3d x = forward - forward.dot(up) * up;
  if (x.norm() < 1e-6) x = up.unitOrthogonal();
  x.normalize();
  w.rotation.row(0) = x.transpose();
  w.rotation.row(1) = up.cross(x).transpose();
  w.rotation.row(2) = up.transpose();
  std::vector<double> ankle_heights;
  Eigen::Vector3d ankle_mean = Eigen::Vector3d::Zero();
  for (const FramePoint& p : points) {
    if (p.joint != kRAnkle && p.joint != kLAnkle) continue;
    ankle_heights.push_back(w.scale * up.dot(p.position));
    ankle_mean += w.scale * (w.rotation * p.position);
  }
  ankle_mean /= static_cast<double>(ankle_heights.size());
  const double floor = Percentile(ankle_heights, 0.05) - kAnkleHeight * person_height;
  w.translation = Eigen::Vector3d(-ankle_mean.x(), -ankle_mean.y(), -floor);
  return w;
}

}  // namespace tcap
