// The palm detector imported at 128 x 128 (handdetect-128, the default) against the
// exported 256 x 256 model: on the group photo's wrist RoIs it must confirm (through the
// hand landmark network) every hand the 256 model confirms, at a fraction of the time.
#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/imgcodecs.hpp>

#include "edge/detectors/hand_backends.h"
#include "edge/detectors/movenet_body_detector.h"
#include "edge/detectors/person_rois.h"
#include "tests/support/error_message.h"
#include "tests/edge/detectors/real_assets.h"

namespace tcap {
namespace {

struct PalmRun {
  std::vector<Eigen::Vector2d> wrists;  // of the distinct confirmed hands
  double ms_per_roi = 0;
};

PalmRun ConfirmedHands(const cv::Mat& image, const std::vector<MoveNetPerson>& people, const std::string& model) {
  HandBackendOptions o;
  o.model_dir = testing::ModelDir();
  o.track = false;
  o.palm_model = model;
  o.hands = "lite";
  HandBackends hands(o);
  const ViewFrame frame{0, 0, &image};
  PalmRun run;
  int rois = 0;
  for (const MoveNetPerson& p : people) {
    for (const bool left : {true, false}) {
      const std::optional<PixelBox> roi = HandRoiOf(p.keypoints, left, PersonRoiOptions{});
      if (!roi) continue;
      ++rois;
      const auto start = std::chrono::steady_clock::now();
      const std::vector<DetectedBox> palms = hands.palms.Detect(frame, *roi);
      run.ms_per_roi += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for (const DetectedBox& b : palms) {
        hands.keypoints.DetectInBox(frame, b);  // at the palm's angle
        const HandLandmarks lm = hands.network.Run(frame, b.box);
        if (lm.score < 0.5) continue;
        const Eigen::Vector2d wrist = lm.image.col(0).head<2>();
        if (std::none_of(run.wrists.begin(), run.wrists.end(), [&](const Eigen::Vector2d& w) { return (w - wrist).norm() < 20; }))
          run.wrists.push_back(wrist);
      }
    }
  }
  run.ms_per_roi /= std::max(1, rois);
  return run;
}

TEST(PalmInputSize, The128GridConfirmsTheHandsOfThe256Model) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const cv::Mat samples = cv::imread((testing::Assets() / "samples.jpg").string());
  ASSERT_FALSE(samples.empty());
  const cv::Mat image = samples(cv::Rect(0, 196, 1280, 962)).clone();
  MoveNetBodyOptions body;
  body.model_dir = testing::ModelDir();
  body.model = "movenet-multipose-384x640";
  const std::vector<MoveNetPerson> people = MoveNetBodyDetector(body).Detect(image).people;
  const PalmRun full = ConfirmedHands(image, people, "handdetect");
  const PalmRun coarse = ConfirmedHands(image, people, "handdetect-128");
  std::cout << "[ palm ] 256: " << full.wrists.size() << " hands, " << full.ms_per_roi << " ms per RoI; 128: "
            << coarse.wrists.size() << " hands, " << coarse.ms_per_roi << " ms per RoI\n";
  ASSERT_GE(full.wrists.size(), 2u);
  for (const Eigen::Vector2d& w : full.wrists) {
    EXPECT_TRUE(std::any_of(coarse.wrists.begin(), coarse.wrists.end(),
                            [&](const Eigen::Vector2d& c) { return (c - w).norm() < 20; }))
        << "the 256 model's hand at (" << w.x() << ", " << w.y() << ") is missed at 128";
  }
}

TEST(PalmInputSize, AnUnknownPalmModelIsNamed) {
  HandBackendOptions o;
  o.model_dir = "/x";
  o.palm_model = "handdetect-64";
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("palm_model"), std::string::npos);
}

}  // namespace
}  // namespace tcap
