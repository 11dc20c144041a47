#include "common/body_model/smplx_layout.h"

#include <stdexcept>
#include <string>

namespace tcap::smplx {
namespace {

constexpr std::array<std::string_view, kJointCount> kNames = {
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2", "left_ankle", "right_ankle",
    "spine3", "left_foot", "right_foot", "neck", "left_collar", "right_collar", "head", "left_shoulder",
    "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist", "jaw", "left_eye_smplhf",
    "right_eye_smplhf", "left_index1", "left_index2", "left_index3", "left_middle1", "left_middle2",
    "left_middle3", "left_pinky1", "left_pinky2", "left_pinky3", "left_ring1", "left_ring2", "left_ring3",
    "left_thumb1", "left_thumb2", "left_thumb3", "right_index1", "right_index2", "right_index3",
    "right_middle1", "right_middle2", "right_middle3", "right_pinky1", "right_pinky2", "right_pinky3",
    "right_ring1", "right_ring2", "right_ring3", "right_thumb1", "right_thumb2", "right_thumb3"};

// SMPL-X's kintree_table, first row.
constexpr std::array<int, kJointCount> kParents = {
    -1, 0,  0,  0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  9,  9,  12, 13, 14, 16, 17, 18, 19, 15, 15, 15, 20, 25, 26,
    20, 28, 29, 20, 31, 32, 20, 34, 35, 20, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50, 21, 52, 53};

}  // namespace

const std::array<int, kJointCount>& Parents() { return kParents; }

std::string_view JointName(int joint) {
  if (joint < 0 || joint >= kJointCount) throw std::out_of_range("SMPL-X joint index " + std::to_string(joint));
  return kNames[joint];
}

int JointIndex(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kNames[j] == name) return j;
  }
  return -1;
}

bool IsAncestorOrSelf(int ancestor, int joint) {
  for (int j = joint; j >= 0; j = kParents[j]) {
    if (j == ancestor) return true;
  }
  return false;
}

}  // namespace tcap::smplx

namespace tcap {

Eigen::VectorXd BodyModelParams::Joints(int first_joint, int count) const {
  if (first_joint < 0 || count < 0 || first_joint + count > smplx::kJointCount) {
    throw std::out_of_range("BodyModelParams::Joints: joints " + std::to_string(first_joint) + "+" +
                            std::to_string(count));
  }
  Eigen::VectorXd out(3 * count);
  for (int i = 0; i < count; ++i) out.segment<3>(3 * i) = pose.col(first_joint + i);
  return out;
}

void BodyModelParams::SetJoints(int first_joint, const Eigen::VectorXd& axis_angles) {
  const int count = static_cast<int>(axis_angles.size() / 3);
  if (axis_angles.size() % 3 != 0 || first_joint < 0 || first_joint + count > smplx::kJointCount) {
    throw std::out_of_range("BodyModelParams::SetJoints: " + std::to_string(axis_angles.size()) +
                            " values from joint " + std::to_string(first_joint));
  }
  for (int i = 0; i < count; ++i) pose.col(first_joint + i) = axis_angles.segment<3>(3 * i);
}

Eigen::Matrix<double, smplx::kParamCount, 1> BodyModelParams::ToVector() const {
  Eigen::Matrix<double, smplx::kParamCount, 1> v;
  v.segment<3>(smplx::kTranslOffset) = transl;
  for (int j = 0; j < smplx::kJointCount; ++j) v.segment<3>(smplx::kPoseOffset + 3 * j) = pose.col(j);
  v.segment<smplx::kShapeCount>(smplx::kBetasOffset) = betas;
  v.segment<smplx::kExpressionCount>(smplx::kExpressionOffset) = expression;
  return v;
}

BodyModelParams BodyModelParams::FromVector(const double* values) {
  BodyModelParams p;
  p.transl = Eigen::Map<const Eigen::Vector3d>(values + smplx::kTranslOffset);
  for (int j = 0; j < smplx::kJointCount; ++j) {
    p.pose.col(j) = Eigen::Map<const Eigen::Vector3d>(values + smplx::kPoseOffset + 3 * j);
  }
  p.betas = Eigen::Map<const Eigen::Matrix<double, smplx::kShapeCount, 1>>(values + smplx::kBetasOffset);
  p.expression =
      Eigen::Map<const Eigen::Matrix<double, smplx::kExpressionCount, 1>>(values + smplx::kExpressionOffset);
  return p;
}

}  // namespace tcap
