#include "fusion/export/humanoid_joints.h"

#include <gtest/gtest.h>

#include <set>

#include "common/body_model/smplx_layout.h"

namespace tcap::exporter {
namespace {

TEST(HumanoidJoints, NamesTheBodyAndThreeJointsPerFinger) {
  const std::vector<HumanoidJoint>& joints = HumanoidJoints();
  ASSERT_EQ(joints.size(), 52u);  // 55 SMPL-X joints without the jaw and eyes
  std::set<std::string> names;
  for (const HumanoidJoint& j : joints) names.insert(j.name);
  EXPECT_EQ(names.size(), 52u) << "names are unique";
  for (const char* name : {"Hips", "Spine", "Chest", "UpperChest", "Neck", "Head", "LeftShoulder", "LeftArm",
                           "LeftForeArm", "LeftHand", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase",
                           "LeftHandThumb1", "LeftHandIndex3", "RightHandMiddle2", "RightHandRing1", "RightHandPinky3"})
    EXPECT_TRUE(names.count(name)) << name;
}

TEST(HumanoidJoints, FollowTheSmplxTreeWithHipsAtTheRoot) {
  const std::vector<HumanoidJoint>& joints = HumanoidJoints();
  EXPECT_EQ(joints[0].name, "Hips");
  EXPECT_EQ(joints[0].parent, -1);
  for (size_t i = 1; i < joints.size(); ++i) {
    ASSERT_GE(joints[i].parent, 0);
    ASSERT_LT(joints[i].parent, static_cast<int>(i)) << "parents first";
    EXPECT_EQ(joints[joints[i].parent].smplx_joint, smplx::Parents()[joints[i].smplx_joint]) << joints[i].name;
  }
  EXPECT_EQ(joints[HumanoidJointIndex("LeftForeArm")].smplx_joint, smplx::kLeftElbow);
  EXPECT_EQ(joints[HumanoidJointIndex("RightHand")].smplx_joint, smplx::kRightWrist);
  EXPECT_EQ(joints[HumanoidJointIndex("LeftShoulder")].smplx_joint, smplx::kLeftCollar);
  EXPECT_EQ(joints[HumanoidJointIndex("LeftHandIndex1")].smplx_joint, smplx::kLeftIndex1);
  EXPECT_EQ(joints[HumanoidJointIndex("RightHandThumb3")].smplx_joint, smplx::kRightThumb3);
  EXPECT_EQ(joints[HumanoidJointIndex("LeftHandPinky2")].smplx_joint, smplx::kLeftPinky2);
  EXPECT_EQ(HumanoidJointIndex("Jaw"), -1);
}

}  // namespace
}  // namespace tcap::exporter
