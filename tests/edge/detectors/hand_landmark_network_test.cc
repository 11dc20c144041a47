// The hand landmark network's geometry helpers on known landmarks, and its handedness on
// real hands and their mirror images.
#include "edge/detectors/hand_landmark_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "edge/detectors/hand_backends.h"
#include "edge/detectors/movenet_body_detector.h"
#include "edge/detectors/person_rois.h"
#include "tests/edge/detectors/real_assets.h"

namespace tcap {
namespace {

// An upright hand (fingers up) of 21 points spanning x in [90, 110], y in [60, 100], with
// the wrist at (100, 100) and the middle MCP at (100, 80); then turned by `angle` about the wrist.
HandLandmarks KnownHand(double angle) {
  HandLandmarks h;
  for (int k = 0; k < 21; ++k) h.image.col(k) << 90 + (k % 5) * 5.0, 100 - (k % 3) * 20.0, 0;
  h.image.col(0) << 100, 100, 0;
  h.image.col(9) << 100, 80, 0;
  const Eigen::Vector2d wrist(100, 100);
  const Eigen::Matrix2d turn = (Eigen::Matrix2d() << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle)).finished();
  for (int k = 0; k < 21; ++k) h.image.col(k).head<2>() = wrist + turn * (h.image.col(k).head<2>() - wrist);
  return h;
}

TEST(HandLandmarkNetwork, UprightAngleTurnsTheFingersUp) {
  EXPECT_NEAR(UprightAngle(KnownHand(0)), 0, 1e-12);
  EXPECT_NEAR(UprightAngle(KnownHand(0.7)), 0.7, 1e-12);
  EXPECT_NEAR(std::abs(UprightAngle(KnownHand(M_PI))), M_PI, 1e-12);  // hanging hand
  HandLandmarks degenerate;
  EXPECT_EQ(UprightAngle(degenerate), 0.0);
}

TEST(HandLandmarkNetwork, HandBoxOfLandmarksIsMeasuredAlongTheHand) {
  // Upright: extent 20 x 40 centred at (100, 80); the box is 1.5 x 40 wide, same centre.
  const PixelBox upright = HandBoxOfLandmarks(KnownHand(0), 1.5);
  EXPECT_NEAR(upright.width, 60, 1e-9);
  EXPECT_NEAR(upright.height, 60, 1e-9);
  EXPECT_NEAR(upright.x + upright.width / 2, 100, 1e-9);
  EXPECT_NEAR(upright.y + upright.height / 2, 80, 1e-9);
  // Turned by 90 degrees about the wrist: the same side (not the axis-aligned extent's),
  // the centre turned with the hand.
  const PixelBox turned = HandBoxOfLandmarks(KnownHand(M_PI / 2), 1.5);
  EXPECT_NEAR(turned.width, 60, 1e-9);
  EXPECT_NEAR(turned.x + turned.width / 2, 120, 1e-9);
  EXPECT_NEAR(turned.y + turned.height / 2, 100, 1e-9);
  const PixelBox diagonal = HandBoxOfLandmarks(KnownHand(M_PI / 4), 1.0);
  EXPECT_NEAR(diagonal.width, 40, 1e-9);
}

TEST(HandLandmarkNetwork, HandednessFollowsAMirror) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  // samples.jpg's group photo: the confident hands of the wrist RoIs, and the same crops
  // of the photo mirrored left to right, where each left hand looks like a right one.
  const cv::Mat samples = cv::imread((testing::Assets() / "samples.jpg").string());
  ASSERT_FALSE(samples.empty());
  const cv::Mat image = samples(cv::Rect(0, 196, 1280, 962)).clone();
  cv::Mat mirrored;
  cv::flip(image, mirrored, 1);
  MoveNetBodyOptions body;
  body.model_dir = testing::ModelDir();
  body.model = "movenet-multipose-384x640";
  const BodyDetections people = MoveNetBodyDetector(body).Detect(image);
  HandBackendOptions options;
  options.model_dir = testing::ModelDir();
  options.track = false;
  HandBackends hands(options), mirror_hands(options);
  const ViewFrame frame{0, 0, &image}, mirror_frame{0, 0, &mirrored};
  std::vector<Eigen::Vector2d> wrists;  // of the distinct hands checked
  for (const MoveNetPerson& person : people.people) {
    for (const bool left : {true, false}) {
      const std::optional<PixelBox> roi = HandRoiOf(person.keypoints, left, PersonRoiOptions{});
      if (!roi) continue;
      for (const DetectedBox& box : hands.detector.Detect(frame, *roi)) {
        hands.keypoints.DetectInBox(frame, box);  // at the palm's angle
        const HandLandmarks found = hands.network.Run(frame, box.box);
        if (found.score < 0.5) continue;
        const PixelBox flipped{image.cols - box.box.x - box.box.width, box.box.y, box.box.width, box.box.height};
        // The mirrored crop turned the other way (a hint, as the palm detector gives).
        mirror_hands.network.HintAngle(mirror_frame, flipped, box.angle ? -*box.angle : 0.0);
        const HandLandmarks in_mirror = mirror_hands.network.Run(mirror_frame, flipped);
        std::cout << "hand at (" << box.box.x << ", " << box.box.y << "): right-hand probability " << found.right_hand
                  << ", mirrored " << in_mirror.right_hand << " (presence " << in_mirror.score << ")\n";
        EXPECT_GT(in_mirror.score, 0.5);
        EXPECT_LT(found.right_hand, 0.5);  // the clear hands of this photo are left hands
        EXPECT_GT(in_mirror.right_hand, 0.5) << "the mirror image of a left hand is a right hand";
        const Eigen::Vector2d wrist = found.image.col(0).head<2>();
        if (std::none_of(wrists.begin(), wrists.end(), [&](const Eigen::Vector2d& w) { return (w - wrist).norm() < 20; }))
          wrists.push_back(wrist);
      }
    }
  }
  EXPECT_GE(wrists.size(), 2u);
}

}  // namespace
}  // namespace tcap
