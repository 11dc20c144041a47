#include "edge/bootstrap/roi_alpha.h"

#include <gtest/gtest.h>

#include "tests/support/front_camera.h"

namespace tcap {
namespace {


PersonInView Person(const Eigen::Vector3d& elbow, const Eigen::Vector3d& wrist) {
  PersonInView p;
  p.id = 4;
  p.joints = Eigen::Matrix4Xd::Zero(4, 25);
  p.associated = Eigen::Matrix3Xd::Zero(3, 25);
  p.joints.col(6) << elbow, 1.0;  // LElbow
  p.joints.col(7) << wrist, 1.0;  // LWrist
  p.associated.col(7) << 550, 400, 0.9;
  return p;
}

TEST(RoiAlpha, Equation1CentreAndRadius) {
  BootstrapOptions options;
  options.hand_extrapolation = 0.5;
  // Elbow 0.2 m left of the wrist at 2 m depth: the hand centre is 0.1 m beyond the wrist.
  const PersonInView person = Person(Eigen::Vector3d(-0.15, 0, 2), Eigen::Vector3d(0.05, 0, 2));
  const std::vector<RoiAlpha> rois = ComputeRoiAlpha(testing::FrontCamera(), {person}, options);
  ASSERT_EQ(rois.size(), 1u);  // right wrist unknown, head unknown
  const RoiAlpha& r = rois[0];
  EXPECT_EQ(r.person_id, 4);
  EXPECT_EQ(r.part, BodyPart::kLeftHand);
  EXPECT_NEAR(r.centre_world.x(), 0.15, 1e-12);
  EXPECT_NEAR(r.centre.x(), 500 + 1000 * 0.15 / 2, 1e-9);  // o = P(O)
  EXPECT_NEAR(r.centre.y(), 400, 1e-9);
  EXPECT_NEAR(r.radius, 1000 * 0.15 / 2, 1e-9);             // r = f R / d
  EXPECT_NEAR(r.box.x, r.centre.x() - r.radius, 1e-9);
  EXPECT_NEAR(r.box.width, 2 * r.radius, 1e-9);
  EXPECT_EQ(r.body_anchor, Eigen::Vector2d(550, 400));
}

TEST(RoiAlpha, OnlyWhereTheWristWasAssociatedAndClippedToTheImage) {
  PersonInView person = Person(Eigen::Vector3d(-0.15, 0, 2), Eigen::Vector3d(0.05, 0, 2));
  person.associated(2, 7) = 0;  // the wrist was not associated in this view
  EXPECT_TRUE(ComputeRoiAlpha(testing::FrontCamera(), {person}, BootstrapOptions{}).empty());
  // Near the left image border: the box is clipped.
  person = Person(Eigen::Vector3d(-0.9, 0, 2), Eigen::Vector3d(-0.95, 0, 2));
  const std::vector<RoiAlpha> rois = ComputeRoiAlpha(testing::FrontCamera(), {person}, BootstrapOptions{});
  ASSERT_EQ(rois.size(), 1u);
  EXPECT_EQ(rois[0].box.x, 0.0);
  EXPECT_LT(rois[0].box.width, 2 * rois[0].radius);
  // Behind the camera: nothing.
  person = Person(Eigen::Vector3d(0, 0, -2), Eigen::Vector3d(0.1, 0, -2));
  EXPECT_TRUE(ComputeRoiAlpha(testing::FrontCamera(), {person}, BootstrapOptions{}).empty());
}

TEST(RoiAlpha, HeadRoiFromTheHeadJoints) {
  PersonInView p = Person(Eigen::Vector3d(0, 0, 3), Eigen::Vector3d(0, 0, 3));
  p.associated(2, 7) = 0;
  p.joints.col(0) << 0.0, -0.1, 3.0, 1.0;   // nose
  p.joints.col(17) << 0.08, -0.1, 3.1, 1.0;  // REar
  p.associated.col(0) << 500, 366.7, 0.8;
  const std::vector<RoiAlpha> rois = ComputeRoiAlpha(testing::FrontCamera(), {p}, BootstrapOptions{});
  ASSERT_EQ(rois.size(), 1u);
  EXPECT_EQ(rois[0].part, BodyPart::kFace);
  EXPECT_NEAR(rois[0].centre_world.x(), 0.04, 1e-12);
  EXPECT_NEAR(rois[0].radius, 1000 * 0.15 / 3.05, 1e-9);
}

TEST(RoiAlpha, RejectsNonBody25People) {
  PersonInView p;
  p.joints = Eigen::Matrix4Xd::Zero(4, 17);
  p.associated = Eigen::Matrix3Xd::Zero(3, 17);
  EXPECT_THROW(ComputeRoiAlpha(testing::FrontCamera(), {p}, BootstrapOptions{}), std::invalid_argument);
  BootstrapOptions bad;
  bad.nms_iou = 0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
