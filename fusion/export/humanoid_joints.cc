#include "fusion/export/humanoid_joints.h"

#include <array>
#include <stdexcept>

#include "common/body_model/smplx_layout.h"

namespace tcap::exporter {
namespace {

/// The humanoid name of every SMPL-X joint ("" for the jaw and eyes, which are not exported).
std::string HumanoidName(int joint) {
  static const std::array<const char*, 22> kBody = {
      "Hips",     "LeftUpLeg",  "RightUpLeg",   "Spine",       "LeftLeg",     "RightLeg",
      "Chest",    "LeftFoot",   "RightFoot",    "UpperChest",  "LeftToeBase", "RightToeBase",
      "Neck",     "LeftShoulder", "RightShoulder", "Head",     "LeftArm",     "RightArm",
      "LeftForeArm", "RightForeArm", "LeftHand", "RightHand"};
  // SMPL-X's finger order within a hand (smplx_layout.h): index, middle, pinky, ring, thumb.
  static const std::array<const char*, 5> kFingers = {"Index", "Middle", "Pinky", "Ring", "Thumb"};
  if (joint < static_cast<int>(kBody.size())) return kBody[joint];
  if (joint < smplx::kLeftHandFirstJoint) return "";
  const bool left = joint < smplx::kRightHandFirstJoint;
  const int k = joint - (left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint);
  return std::string(left ? "LeftHand" : "RightHand") + kFingers[k / 3] + std::to_string(k % 3 + 1);
}

std::vector<HumanoidJoint> MakeHumanoidJoints() {
  std::array<int, smplx::kJointCount> index_of;
  index_of.fill(-1);
  std::vector<HumanoidJoint> joints;
  for (int j = 0; j < smplx::kJointCount; ++j) {
    std::string name = HumanoidName(j);
    if (name.empty()) continue;
    const int smplx_parent = smplx::Parents()[j];
    const int parent = smplx_parent < 0 ? -1 : index_of[smplx_parent];
    if (smplx_parent >= 0 && parent < 0) throw std::logic_error("humanoid joint " + name + " has no exported parent");
    index_of[j] = static_cast<int>(joints.size());
    joints.push_back({std::move(name), j, parent});
  }
  return joints;
}

}  // namespace

const std::vector<HumanoidJoint>& HumanoidJoints() {
  static const std::vector<HumanoidJoint> joints = MakeHumanoidJoints();
  return joints;
}

int HumanoidJointIndex(const std::string& name) {
  const std::vector<HumanoidJoint>& joints = HumanoidJoints();
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace tcap::exporter
