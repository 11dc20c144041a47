#include "synthetic/arm_ik.h"

#include <Eigen/Cholesky>
#include <algorithm>

#include "common/body_model/model_point_evaluator.h"

namespace tcap {

double ReachWithArm(const BodyModel& model, bool left, const Eigen::Vector3d& target, BodyModelParams* params,
                    int iterations) {
  const int shoulder = left ? smplx::kLeftShoulder : smplx::kRightShoulder;
  const int elbow = left ? smplx::kLeftElbow : smplx::kRightElbow;
  const int wrist = left ? smplx::kLeftWrist : smplx::kRightWrist;
  const double flex_sign = left ? -1.0 : 1.0;  // elbow flexion about y: -y on the left arm (along +x)
  ModelPointEvaluator evaluator(model, {ModelPoint::Joint(wrist)});
  Eigen::Matrix3Xd position;
  ModelPointEvaluator::Jacobian jacobian;
  double flex = std::max(0.0, flex_sign * params->pose(1, elbow));
  params->pose.col(elbow) = Eigen::Vector3d(0, flex_sign * flex, 0);
  for (int it = 0; it < iterations; ++it) {
    auto x = params->ToVector();
    evaluator.Evaluate(x.data(), &position, &jacobian);
    const Eigen::Vector3d error = target - position.col(0);
    if (error.norm() < 1e-4) break;
    Eigen::Matrix<double, 3, 4> J;
    J.leftCols<3>() = jacobian.block<3, 3>(0, smplx::kPoseOffset + 3 * shoulder);
    J.col(3) = flex_sign * jacobian.block<3, 1>(0, smplx::kPoseOffset + 3 * elbow + 1);
    const Eigen::Matrix4d H = J.transpose() * J + 0.01 * Eigen::Matrix4d::Identity();
    const Eigen::Vector4d step = H.ldlt().solve(J.transpose() * error);
    params->pose.col(shoulder) += step.head<3>();
    flex = std::clamp(flex + step(3), 0.0, 2.5);
    params->pose.col(elbow) = Eigen::Vector3d(0, flex_sign * flex, 0);
  }
  auto x = params->ToVector();
  evaluator.Evaluate(x.data(), &position, nullptr);
  return (target - position.col(0)).norm();
}

}  // namespace tcap
