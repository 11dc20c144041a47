#include "fusion/export/vmc_frame.h"

#include <algorithm>

#include "common/body_model/smplx_layout.h"
#include "common/geometry/rotation.h"
#include "fusion/export/humanoid_joints.h"

namespace tcap::exporter {
namespace {

/// Model frame -> avatar frame: x mirrored.
const Eigen::Matrix3d& ModelToAvatar() {
  static const Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  return m;
}

/// tcap world (z up) -> Unity world (y up): y and z swapped.
const Eigen::Matrix3d& WorldToUnity() {
  static const Eigen::Matrix3d m = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, 1, 0, 1, 0).finished();
  return m;
}

/// Unity's name for a humanoid joint name (humanoid_joints.h).
std::string UnityName(const std::string& humanoid) {
  static const std::pair<const char*, const char*> kBody[] = {
      {"Arm", "UpperArm"}, {"ForeArm", "LowerArm"}, {"UpLeg", "UpperLeg"}, {"Leg", "LowerLeg"}, {"ToeBase", "Toes"}};
  for (const char* side : {"Left", "Right"}) {
    const std::string prefix = side;
    if (humanoid.rfind(prefix, 0) != 0) continue;
    const std::string rest = humanoid.substr(prefix.size());
    for (const auto& [ours, unity] : kBody)
      if (rest == ours) return prefix + unity;
    if (rest.rfind("Hand", 0) == 0 && rest.size() > 4) {  // e.g. HandIndex1 -> IndexProximal
      std::string finger = rest.substr(4, rest.size() - 5);
      if (finger == "Pinky") finger = "Little";
      static const char* kPhalanx[] = {"Proximal", "Intermediate", "Distal"};
      return prefix + finger + kPhalanx[rest.back() - '1'];
    }
  }
  return humanoid;  // Hips, Spine, Chest, UpperChest, Neck, Head, <Side>Shoulder, <Side>Hand, <Side>Foot
}

}  // namespace

const std::vector<std::string>& UnityBoneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const HumanoidJoint& j : HumanoidJoints()) out.push_back(UnityName(j.name));
    return out;
  }();
  return names;
}

VmcFrame MakeVmcFrame(const BodyModel& model, const FittedPerson& person) {
  const Eigen::Matrix3Xd rest = model.RestJoints(person.params);
  const std::vector<HumanoidJoint>& joints = HumanoidJoints();
  const Eigen::Matrix3d& A = ModelToAvatar();
  VmcFrame frame;
  for (size_t i = 0; i < joints.size(); ++i) {
    const int j = joints[i].smplx_joint;
    const Eigen::Matrix3d local = AxisAngleToMatrix(person.params.pose.col(j));
    VmcBone bone{UnityBoneNames()[i], {}, {}};
    if (joints[i].parent < 0) {  // Hips: the global orientation, placed in the world
      bone.position = WorldToUnity() * person.joints.col(j);
      bone.rotation = Eigen::Quaterniond(WorldToUnity() * local * A);
    } else {
      bone.position = A * (rest.col(j) - rest.col(joints[joints[i].parent].smplx_joint));
      bone.rotation = Eigen::Quaterniond(A * local * A);
    }
    bone.rotation.normalize();
    frame.bones.push_back(std::move(bone));
  }
  const double jaw = person.params.pose(0, smplx::kJaw);  // opening: rotation about the model's x
  frame.blends.emplace_back("A", std::clamp(jaw / kJawFullyOpenRad, 0.0, 1.0));
  for (int k = 0; k < person.params.expression.size(); ++k)
    frame.blends.emplace_back("tcap_expression_" + std::to_string(k), person.params.expression(k));
  return frame;
}

}  // namespace tcap::exporter
