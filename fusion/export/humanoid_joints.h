#pragma once
/// @file The humanoid joint names that animation tools and game engines map (Blender's
/// rigs, Unity's Humanoid, Unreal's retargeter, Mixamo) for the SMPL-X joints an export
/// carries: the 22 body joints and 3 joints per finger, 52 in all. The jaw and eyes are
/// left out (no humanoid standard has them as bones of the body).
///
///   pelvis Hips; spine1 Spine; spine2 Chest; spine3 UpperChest; neck Neck; head Head;
///   left/right: collar <Side>Shoulder, shoulder <Side>Arm, elbow <Side>ForeArm,
///   wrist <Side>Hand, hip <Side>UpLeg, knee <Side>Leg, ankle <Side>Foot,
///   foot <Side>ToeBase; fingers <Side>Hand<Finger><1..3> (Thumb, Index, Middle, Ring,
///   Pinky; 1 at the knuckle), e.g. LeftHandIndex1.

#include <string>
#include <vector>

namespace tcap::exporter {

/// One exported joint.
struct HumanoidJoint {
  std::string name;  ///< e.g. "LeftForeArm"
  int smplx_joint = 0;  ///< smplx::Joint index
  int parent = -1;   ///< index into HumanoidJoints() (-1 for Hips); parents come first
};

/// The 52 joints in SMPL-X index order (so parents precede children), Hips first.
const std::vector<HumanoidJoint>& HumanoidJoints();

/// Index into HumanoidJoints() of the joint called `name`, or -1.
int HumanoidJointIndex(const std::string& name);

}  // namespace tcap::exporter
