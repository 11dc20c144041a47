#include "fusion/fitting/body_initializer.h"

#include <Eigen/Geometry>
#include <stdexcept>

#include "common/geometry/rotation.h"
#include "common/skeleton/body25.h"

namespace tcap {
namespace {

using namespace body25;

struct Bone {
  int joint, child;      // SMPL-X
  int from, to;          // BODY_25
};

// Parents before children, so each bone is aligned after the bones above it.
constexpr Bone kBones[] = {
    {smplx::kLeftShoulder, smplx::kLeftElbow, kLShoulder, kLElbow},
    {smplx::kLeftElbow, smplx::kLeftWrist, kLElbow, kLWrist},
    {smplx::kRightShoulder, smplx::kRightElbow, kRShoulder, kRElbow},
    {smplx::kRightElbow, smplx::kRightWrist, kRElbow, kRWrist},
    {smplx::kLeftHip, smplx::kLeftKnee, kLHip, kLKnee},
    {smplx::kLeftKnee, smplx::kLeftAnkle, kLKnee, kLAnkle},
    {smplx::kRightHip, smplx::kRightKnee, kRHip, kRKnee},
    {smplx::kRightKnee, smplx::kRightAnkle, kRKnee, kRAnkle},
};

}  // namespace

BodyModelParams InitializeFromSkeleton(const BodyModel& model, const Skeleton3D& skeleton, const BodyModelParams& shape) {
  if (skeleton.joints.cols() != 25) {
    throw std::invalid_argument("InitializeFromSkeleton: skeleton has " + std::to_string(skeleton.joints.cols()) +
                                " joints, expected 25 (BODY_25)");
  }
  BodyModelParams params;
  params.betas = shape.betas;
  params.expression = shape.expression;
  const auto seen = [&](int j) { return skeleton.joints(3, j) > 0; };
  const auto at = [&](int j) -> Eigen::Vector3d { return skeleton.joints.col(j).head<3>(); };
  const Eigen::Matrix3Xd rest = model.RestJoints(params);

  Eigen::Vector3d pelvis;
  if (seen(kMidHip)) {
    pelvis = at(kMidHip);
  } else {
    pelvis.setZero();
    int n = 0;
    for (int j = 0; j < 25; ++j) {
      if (seen(j)) pelvis += at(j), ++n;
    }
    if (n == 0) return params;
    pelvis /= n;
  }
  Eigen::Vector3d left = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
  if (seen(kLHip) && seen(kRHip)) left = at(kLHip) - at(kRHip);
  else if (seen(kLShoulder) && seen(kRShoulder)) left = at(kLShoulder) - at(kRShoulder);
  if (seen(kNeck) && seen(kMidHip)) up = at(kNeck) - at(kMidHip);
  if (left.norm() > 1e-6 && up.norm() > 1e-6) {
    up.normalize();
    left = (left - left.dot(up) * up).normalized();
    Eigen::Matrix3d world_from_model;
    world_from_model << left, up, left.cross(up);
    params.pose.col(0) = MatrixToAxisAngle(world_from_model);
  }
  params.transl = pelvis - rest.col(smplx::kPelvis);

  for (const Bone& bone : kBones) {
    if (!seen(bone.from) || !seen(bone.to)) continue;
    const Eigen::Vector3d observed = at(bone.to) - at(bone.from);
    if (observed.norm() < 1e-6) continue;
    const PosedBody posed = model.Pose(params, false);
    const Eigen::Matrix3d& parent_rotation = posed.rotations[smplx::Parents()[bone.joint]];
    const Eigen::Vector3d rest_direction = (rest.col(bone.child) - rest.col(bone.joint)).normalized();
    const Eigen::Vector3d wanted = parent_rotation.transpose() * observed.normalized();
    params.pose.col(bone.joint) =
        MatrixToAxisAngle(Eigen::Quaterniond::FromTwoVectors(rest_direction, wanted).toRotationMatrix());
  }
  return params;
}

}  // namespace tcap
