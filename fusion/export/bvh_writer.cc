#include "fusion/export/bvh_writer.h"

#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "common/geometry/rotation.h"
#include "fusion/export/text_file.h"

namespace tcap::exporter {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

std::string Vector(const Eigen::Vector3d& v) { return fmt::format("{:.6f} {:.6f} {:.6f}", v.x(), v.y(), v.z()); }

/// Children of every joint, in joint order.
std::vector<std::vector<int>> Children(const AnimatedSkeleton& s) {
  std::vector<std::vector<int>> children(s.joints.size());
  for (int j = 1; j < s.joint_count(); ++j) children[s.joints[j].parent].push_back(j);
  return children;
}

/// Writes joint `j` and its subtree; appends the joints in the order their channels come.
void WriteJoint(const AnimatedSkeleton& s, const std::vector<std::vector<int>>& children, int j, double units,
                int depth, std::string* text, std::vector<int>* order) {
  const std::string indent(2 * depth, ' ');
  const SkeletonJoint& joint = s.joints[j];
  order->push_back(j);
  if (j == 0) {
    *text += fmt::format("ROOT {}\n{{\n  OFFSET 0.000000 0.000000 0.000000\n", joint.name);
    *text += "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  } else {
    *text += fmt::format("{}JOINT {}\n{}{{\n", indent, joint.name, indent);
    *text += fmt::format("{}  OFFSET {}\n{}  CHANNELS 3 Zrotation Xrotation Yrotation\n", indent,
                         Vector(units * joint.rest_offset), indent);
  }
  for (int c : children[j]) WriteJoint(s, children, c, units, depth + 1, text, order);
  if (children[j].empty())
    *text += fmt::format("{}  End Site\n{}  {{\n{}    OFFSET {}\n{}  }}\n", indent, indent, indent,
                         Vector(units * joint.end_site), indent);
  *text += fmt::format("{}}}\n", indent);
}

/// Each joint's rotation relative to its parent in BVH's axes (the root's: from BVH's world).
Eigen::Matrix3d LocalRotation(const AnimatedSkeleton& s, const SkeletonPose& pose, int j) {
  const Eigen::Matrix3d world = pose.world_from_joint[j].linear();
  if (j == 0) return BvhFromWorld() * world;
  return pose.world_from_joint[s.joints[j].parent].linear().transpose() * world;
}

}  // namespace

void BvhOptions::Validate() const {
  if (!(units_per_metre > 0))
    throw std::invalid_argument("BvhOptions.units_per_metre must be > 0, found " + std::to_string(units_per_metre));
}

Eigen::Matrix3d BvhFromWorld() {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return m;
}

std::string BvhText(const AnimatedSkeleton& s, const BvhOptions& options) {
  options.Validate();
  CheckAnimatedSkeleton(s);
  std::string text = "HIERARCHY\n";
  std::vector<int> order;
  WriteJoint(s, Children(s), 0, options.units_per_metre, 0, &text, &order);
  text += fmt::format("MOTION\nFrames: {}\nFrame Time: {:.8f}\n", s.frame_count(), 1.0 / s.fps);
  std::vector<Eigen::Vector3d> previous(s.joints.size(), Eigen::Vector3d::Zero());  // radians, per joint
  for (const SkeletonPose& pose : s.frames) {
    const Eigen::Vector3d root = options.units_per_metre * (BvhFromWorld() * pose.world_from_joint[0].translation());
    std::string line = Vector(root);
    for (int j : order) {
      previous[j] = MatrixToEulerZxy(LocalRotation(s, pose, j), previous[j]);
      line += ' ';
      line += Vector(kDegrees * previous[j]);
    }
    text += line + "\n";
  }
  return text;
}

void WriteBvh(const std::string& path, const AnimatedSkeleton& skeleton, const BvhOptions& options) {
  WriteTextFile(path, BvhText(skeleton, options));
}

}  // namespace tcap::exporter
