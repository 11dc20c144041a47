#include "edge/detectors/hand_pose_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "common/body_model/builtin_model.h"
#include "common/geometry/rotation.h"

namespace tcap {
namespace {

// The 21 hand keypoints of the built-in model's hand with `pose` and camera-frame
// `orientation`, wrist-relative, as a landmark network would report them (scaled).
Eigen::Matrix3Xd Landmarks(bool left, const Eigen::Matrix<double, 45, 1>& pose, const Eigen::Vector3d& orientation,
                           double scale) {
  const BodyModel& model = BuiltinBodyModel();
  BodyModelParams params;
  params.pose.col(0) = orientation;
  params.SetJoints(left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, pose);
  const Eigen::Matrix3Xd p = model.Points(params, left ? model.keypoints().left_hand : model.keypoints().right_hand);
  return scale * (p.colwise() - p.col(0));
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::AngleAxisd(AxisAngleToMatrix(a).transpose() * AxisAngleToMatrix(b)).angle();
}

TEST(HandPoseFit, RecoversOrientationAndKeypointsOfAKnownHand) {
  const BodyModel& model = BuiltinBodyModel();
  for (const bool left : {true, false}) {
    Eigen::Matrix<double, 45, 1> pose = left ? model.data().left_hand_mean : model.data().right_hand_mean;
    pose *= 1.5;  // a tighter curl than the prior's
    const Eigen::Vector3d orientation(0.4, -1.2, 0.7);
    const Eigen::Matrix3Xd target = Landmarks(left, pose, orientation, 0.9);  // a smaller hand
    const HandPoseFit fit = FitHandPose(model, left, target);
    EXPECT_LT(AngleBetween(fit.regression.orientation, orientation), 0.1) << left;
    // The fitted hand reproduces the landmarks (at model scale) to a few millimetres.
    const Eigen::Matrix3Xd fitted = Landmarks(left, fit.regression.pose, fit.regression.orientation, 1.0);
    EXPECT_LT((fitted - target / 0.9).colwise().norm().maxCoeff(), 0.006) << left;
    EXPECT_LT(fit.rms_error_m, 0.004) << left;
  }
}

TEST(HandPoseFit, TheOtherSidesHandFitsWorse) {
  const BodyModel& model = BuiltinBodyModel();
  Eigen::Matrix<double, 45, 1> pose = model.data().left_hand_mean * 1.5;
  const Eigen::Matrix3Xd left_hand = Landmarks(true, pose, Eigen::Vector3d(0.3, 0.5, -0.2), 1.0);
  const double own = FitHandPose(model, true, left_hand).rms_error_m;
  const double other = FitHandPose(model, false, left_hand).rms_error_m;
  EXPECT_GT(other, 2 * own + 0.002);
}

TEST(HandPoseFit, RejectsBadInput) {
  EXPECT_THROW(FitHandPose(BuiltinBodyModel(), true, Eigen::Matrix3Xd::Zero(3, 20)), std::invalid_argument);
  HandPoseFitOptions o;
  o.iterations = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
