#pragma once
/// @file A world frame from the people in a reconstruction of unknown scale and orientation:
/// up from their torsos, scale from their standing height, floor under their ankles.

#include <Eigen/Core>
#include <vector>

namespace tcap {

/// One triangulated body keypoint: frame, person within it, BODY_25 joint, position
/// (reconstruction units).
struct FramePoint {
  int frame = 0;
  int person = 0;
  int joint = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// world_from_reconstruction: X_world = scale * rotation * X + translation.
struct WorldFrame {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// Up is the mean direction from mid-hip to neck (people stand and walk upright more than
/// they bend); scale makes the 90th percentile of the nose's height above the ankles'
/// midpoint (or the one ankle seen) 0.871 * person_height (a standing adult's nose at 0.91
/// of stature, the ankle joint at 0.039: Drillis & Contini, 1966); the floor is
/// 0.039 * person_height below the 5th percentile of the ankles' height, and the origin lies on it below the ankles' mean. `forward` (a
/// reconstruction direction, e.g. the first camera's optical axis) becomes the world x
/// axis, projected onto the floor.
/// @throws std::invalid_argument when the points hold no mid-hip/neck pair or no frame
///         with the nose and an ankle (say that the people must be seen whole).
WorldFrame WorldFrameFromPeople(const std::vector<FramePoint>& points, double person_height,
                                const Eigen::Vector3d& forward);

}  // namespace tcap
