#include "edge/bootstrap/regressed_hand.h"

#include "common/geometry/rotation.h"
#include "edge/bootstrap/part_scores.h"

namespace tcap {

Eigen::Matrix2Xd ProjectRegressedHand(const BodyModel& model, const Camera& camera, bool left,
                                      const Eigen::Matrix<double, 45, 1>& hand_pose, const Eigen::Vector3d& orientation,
                                      const Eigen::Vector3d& wrist_world) {
  // With every body joint at rest the wrist frame is the global orientation.
  BodyModelParams params;
  params.pose.col(0) = MatrixToAxisAngle(camera.R().transpose() * AxisAngleToMatrix(orientation));
  params.SetJoints(left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, hand_pose);
  const Eigen::Matrix3Xd hand = model.Points(params, left ? model.keypoints().left_hand : model.keypoints().right_hand);
  Eigen::Matrix2Xd pixels(2, hand.cols());
  for (int k = 0; k < hand.cols(); ++k) {
    Eigen::Vector2d p(-1e6, -1e6);
    camera.Project(wrist_world + hand.col(k) - hand.col(0), &p);
    pixels.col(k) = p;
  }
  return pixels;
}

void ScoreHandObservation(const BodyModel& model, const Camera& camera, const Eigen::Vector3d& wrist_world,
                          const std::optional<Eigen::Vector2d>& body_wrist, PartObservation* o) {
  const double diag = o->box.Diagonal();
  const Eigen::Matrix2Xd regressed = ProjectRegressedHand(model, camera, o->part == BodyPart::kLeftHand,
                                                          o->regressed_pose, o->regressed_orientation, wrist_world);
  o->zeta = CrossModalityScore(regressed, o->keypoints, diag);
  o->xi = body_wrist && o->keypoints(2, 0) > 0 ? CrossScaleScore(*body_wrist, o->keypoints.col(0).head<2>(), diag) : 0.0;
}

}  // namespace tcap
