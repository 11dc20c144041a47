#include "fusion/quality/motion_statistics.h"

#include <cmath>
#include <limits>

namespace tcap::quality {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Sums of one joint's differences before they become means.
struct MotionSums {
  std::size_t speed_samples = 0, acceleration_samples = 0;
  double speed = 0.0, acceleration = 0.0;
};

}  // namespace

std::vector<JointMotion> MeasureMotion(const TrackSamples& track, int joint_count, double fps) {
  std::vector<MotionSums> sums(joint_count);
  const std::size_t n = track.frame_ids.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (track.frame_ids[i + 1] != track.frame_ids[i] + 1) continue;
    const bool triple = i >= 1 && track.frame_ids[i - 1] + 1 == track.frame_ids[i];
    const Eigen::Matrix4Xd& now = *track.joints[i];
    const Eigen::Matrix4Xd& next = *track.joints[i + 1];
    for (int j = 0; j < joint_count; ++j) {
      if (!Estimated(now, j) || !Estimated(next, j)) continue;
      sums[j].speed += (next.col(j).head<3>() - now.col(j).head<3>()).norm();
      ++sums[j].speed_samples;
      if (!triple || !Estimated(*track.joints[i - 1], j)) continue;
      const Eigen::Matrix4Xd& previous = *track.joints[i - 1];
      sums[j].acceleration += (next.col(j).head<3>() - 2.0 * now.col(j).head<3>() + previous.col(j).head<3>()).norm();
      ++sums[j].acceleration_samples;
    }
  }
  std::vector<JointMotion> out(joint_count);
  for (int j = 0; j < joint_count; ++j) {
    out[j].samples = sums[j].acceleration_samples;
    const bool known = fps > 0.0;
    out[j].mean_speed = known && sums[j].speed_samples ? sums[j].speed / sums[j].speed_samples * fps : kNaN;
    out[j].mean_acceleration =
        known && sums[j].acceleration_samples ? sums[j].acceleration / sums[j].acceleration_samples * fps * fps : kNaN;
  }
  return out;
}

JointMotion PoolMotion(const std::vector<JointMotion>& joints) {
  JointMotion pooled;
  double acceleration = 0.0, speed = 0.0;
  for (const JointMotion& m : joints) {
    if (m.samples == 0 || std::isnan(m.mean_acceleration)) continue;
    pooled.samples += m.samples;
    acceleration += m.mean_acceleration * m.samples;
    speed += m.mean_speed * m.samples;
  }
  pooled.mean_acceleration = pooled.samples ? acceleration / pooled.samples : kNaN;
  pooled.mean_speed = pooled.samples ? speed / pooled.samples : kNaN;
  return pooled;
}

}  // namespace tcap::quality
