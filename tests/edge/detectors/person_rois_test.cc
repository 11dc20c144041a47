#include "edge/detectors/person_rois.h"

#include <gtest/gtest.h>

#include "tests/support/error_message.h"

namespace tcap {
namespace {

// A person facing the camera at 200 px per metre: shoulders 0.36 m apart, torso 0.5 m.
Eigen::Matrix3Xd Person() {
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Zero(3, 17);
  auto set = [&](int k, double x, double y) { p.col(k) << x, y, 0.9; };
  set(0, 500, 100);                  // nose
  set(5, 464, 200), set(6, 536, 200);  // shoulders (72 px = 0.36 m)
  set(11, 470, 300), set(12, 530, 300);  // hips: torso 100 px = 0.5 m
  set(7, 440, 260), set(9, 440, 300);    // left elbow, wrist: forearm straight down, 40 px
  return p;
}

TEST(PersonRois, ScaleIsTheLongestSegmentEstimate) {
  EXPECT_NEAR(*PixelsPerMetre(Person(), 0.2), 200.0, 1e-9);
  Eigen::Matrix3Xd turned = Person();
  turned(0, 5) = turned(0, 6) = 500;  // seen side on: shoulders collapse, the torso still gives the scale
  EXPECT_NEAR(*PixelsPerMetre(turned, 0.2), 200.0, 1e-9);
  Eigen::Matrix3Xd close_up = Eigen::Matrix3Xd::Zero(3, 17);
  close_up.col(1) << 100, 100, 0.9;
  close_up.col(2) << 165, 100, 0.9;  // eyes 65 px = 0.065 m
  EXPECT_NEAR(*PixelsPerMetre(close_up, 0.2), 1000.0, 1e-9);
  EXPECT_FALSE(PixelsPerMetre(Eigen::Matrix3Xd::Zero(3, 17), 0.2).has_value());
}

TEST(PersonRois, HandRoiLiesBeyondTheWristAndGrowsWithThePerson) {
  PersonRoiOptions o;
  Eigen::Vector2d anchor;
  const PixelBox roi = *HandRoiOf(Person(), true, o, &anchor);
  EXPECT_EQ(anchor, Eigen::Vector2d(440, 300));
  // Centre 0.35 forearms (14 px) below the wrist; side 2 x 0.15 m x 200 px/m = 60 px.
  EXPECT_NEAR(roi.x + roi.width / 2, 440, 1e-9);
  EXPECT_NEAR(roi.y + roi.height / 2, 314, 1e-9);
  EXPECT_NEAR(roi.width, 60, 1e-9);
  EXPECT_NEAR(roi.height, 60, 1e-9);
  EXPECT_FALSE(HandRoiOf(Person(), false, o).has_value()) << "the right wrist is not detected";

  Eigen::Matrix3Xd twice = Person();
  twice.topRows<2>() *= 2;
  EXPECT_NEAR(HandRoiOf(twice, true, o)->width, 120, 1e-9);
}

TEST(PersonRois, HeadRoiIsCentredOnTheHeadKeypoints) {
  PersonRoiOptions o;
  Eigen::Matrix3Xd p = Person();
  p.col(3) << 480, 100, 0.9;
  p.col(4) << 520, 100, 0.1;  // below min_keypoint_score: ignored
  const PixelBox head = *HeadRoiOf(p, o);
  EXPECT_NEAR(head.x + head.width / 2, 490, 1e-9);  // mean of nose and left ear
  EXPECT_NEAR(head.y + head.height / 2, 100, 1e-9);
  EXPECT_NEAR(head.width, 60, 1e-9);
  o.min_roi_px = 80;
  EXPECT_NEAR(HeadRoiOf(p, o)->width, 80, 1e-9);
  p(2, 0) = p(2, 3) = 0;
  EXPECT_FALSE(HeadRoiOf(p, o).has_value());
}

TEST(PersonRois, ValidateNamesTheField) {
  PersonRoiOptions o;
  o.hand_radius_m = 0;
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("hand_radius_m"),
            std::string::npos);
  EXPECT_THROW(PixelsPerMetre(Eigen::Matrix3Xd::Zero(3, 25), 0.2), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
