#include "edge/detectors/layout_conversion.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/skeleton/layout.h"

namespace tcap {

Eigen::Matrix3Xd Body25FromCoco17(const Eigen::Matrix3Xd& coco) {
  const SkeletonLayout& from = Coco17Layout();
  const SkeletonLayout& to = Body25Layout();
  if (coco.cols() != from.joint_count()) {
    throw std::invalid_argument("Body25FromCoco17: " + std::to_string(coco.cols()) + " keypoints, COCO-17 has 17");
  }
  Eigen::Matrix3Xd body25 = Eigen::Matrix3Xd::Zero(3, to.joint_count());
  for (int j = 0; j < to.joint_count(); ++j) {
    const int c = from.JointIndex(to.joint_names[j]);
    if (c >= 0) body25.col(j) = coco.col(c);
  }
  const auto midpoint = [&](const char* joint, const char* a, const char* b) {
    const Eigen::Vector3d& pa = coco.col(from.JointIndex(a));
    const Eigen::Vector3d& pb = coco.col(from.JointIndex(b));
    body25.col(to.JointIndex(joint)) << 0.5 * (pa.head<2>() + pb.head<2>()), std::min(pa.z(), pb.z());
  };
  midpoint("Neck", "LShoulder", "RShoulder");
  midpoint("MidHip", "LHip", "RHip");
  return body25;
}

}  // namespace tcap
