// Hand tracking on the real networks: frames of one view (the group photo of samples.jpg
// shown again and again) where the hands found in a frame are cropped from their landmarks
// in the next, without the palm detector and mostly with one landmark pass.
#include "edge/detectors/hand_tracking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "edge/detectors/hand_backends.h"
#include "edge/detectors/movenet_body_detector.h"
#include "edge/detectors/person_rois.h"
#include "tests/support/error_message.h"
#include "tests/edge/detectors/real_assets.h"

namespace tcap {
namespace {

struct FrameResult {
  std::vector<HandLandmarks> hands;  // presence >= 0.5, in RoI order (one hand may come from several RoIs)
  int rois_with_a_hand = 0;
};

double MeanDistance(const HandLandmarks& a, const HandLandmarks& b) {
  return (a.image.topRows(2) - b.image.topRows(2)).colwise().norm().mean();
}
double Size(const HandLandmarks& h) { return (h.image.col(0).head<2>() - h.image.col(9).head<2>()).norm(); }

// The hands of `all` that are not another's duplicate (landmarks within a quarter palm).
std::vector<HandLandmarks> Distinct(const std::vector<HandLandmarks>& all) {
  std::vector<HandLandmarks> out;
  for (const HandLandmarks& h : all) {
    if (std::none_of(out.begin(), out.end(), [&](const HandLandmarks& o) { return MeanDistance(o, h) < 0.25 * Size(o); }))
      out.push_back(h);
  }
  return out;
}

class HandTrackingOnTheGroupPhoto : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(testing::ModelDir()) || !std::filesystem::is_directory(testing::Assets()))
      GTEST_SKIP() << "no imported models or sample photos: run scripts/fetch_models.sh and tcap models import";
    const cv::Mat samples = cv::imread((testing::Assets() / "samples.jpg").string());
    image_ = samples(cv::Rect(0, 196, 1280, 962)).clone();
    MoveNetBodyOptions body;
    body.model_dir = testing::ModelDir();
    body.model = "movenet-multipose-384x640";
    for (const MoveNetPerson& p : MoveNetBodyDetector(body).Detect(image_).people) {
      for (const bool left : {true, false}) {
        if (const auto roi = HandRoiOf(p.keypoints, left, PersonRoiOptions{})) rois_.push_back(*roi);
      }
    }
    ASSERT_GE(rois_.size(), 6u);
  }

  // One frame as an edge runs it: each RoI's boxes, each box's landmarks.
  FrameResult Run(HandBackends& hands, int frame) {
    const ViewFrame view{frame, 0, &image_};
    FrameResult out;
    for (const PixelBox& roi : rois_) {
      bool found = false;
      for (const DetectedBox& box : hands.detector.Detect(view, roi)) {
        hands.keypoints.DetectInBox(view, box);  // at the box's angle
        const HandLandmarks lm = hands.network.Run(view, box.box);  // the same passes, cached
        if (lm.score < 0.5) continue;
        out.hands.push_back(lm);
        found = true;
      }
      out.rois_with_a_hand += found;
    }
    return out;
  }

  static HandBackendOptions Options(bool track, int interval) {
    HandBackendOptions o;
    o.model_dir = testing::ModelDir();
    o.track = track;
    o.tracking.search_interval = interval;
    return o;
  }

  cv::Mat image_;
  std::vector<PixelBox> rois_;
};

TEST_F(HandTrackingOnTheGroupPhoto, TrackedHandsSkipThePalmDetectorAndStayPut) {
  HandBackends hands(Options(true, 3));
  const FrameResult first = Run(hands, 0);
  const std::vector<HandLandmarks> hands0 = Distinct(first.hands);
  ASSERT_GE(hands0.size(), 2u);
  EXPECT_EQ(hands.detector.searched_rois(), static_cast<int>(rois_.size()));
  EXPECT_EQ(hands.detector.tracked_rois(), 0);

  const int passes_before = hands.network.forward_count();
  const FrameResult second = Run(hands, 1);
  const int passes = hands.network.forward_count() - passes_before;
  const std::vector<HandLandmarks> hands1 = Distinct(second.hands);
  // No RoI is searched: those holding a tracked hand are answered from tracking, the others
  // are not due (searched in frame 0, interval 3).
  EXPECT_EQ(hands.detector.searched_rois(), static_cast<int>(rois_.size()));
  EXPECT_GE(hands.detector.tracked_rois(), static_cast<int>(hands0.size()));
  EXPECT_EQ(hands.detector.tracked_rois() + hands.detector.skipped_rois(), static_cast<int>(rois_.size()));
  // The same hands, where they were (the image did not change), in one pass per tracked
  // hand (its crop starts at its angle).
  EXPECT_EQ(hands1.size(), hands0.size());
  EXPECT_LE(passes, static_cast<int>(hands0.size()) + 1);
  for (const HandLandmarks& a : hands0) {
    const auto same = std::find_if(hands1.begin(), hands1.end(),
                                   [&](const HandLandmarks& b) { return MeanDistance(a, b) < 0.25 * Size(a); });
    ASSERT_NE(same, hands1.end()) << "a hand of frame 0 is not tracked";
    EXPECT_NEAR(same->right_hand, a.right_hand, 0.3);
  }
  std::cout << "frame 0: " << hands0.size() << " hands, frame 1: " << hands1.size() << " hands in " << passes
            << " landmark passes\n";

  // Frame 3 after a dropped frame 2: nothing to track from, every RoI is searched.
  const int searched = hands.detector.searched_rois();
  Run(hands, 3);
  EXPECT_EQ(hands.detector.searched_rois() - searched, static_cast<int>(rois_.size()));
}

TEST_F(HandTrackingOnTheGroupPhoto, WithoutTrackingEveryFrameSearchesEveryRoi) {
  HandBackends hands(Options(false, 3));
  Run(hands, 0);
  const FrameResult second = Run(hands, 1);
  EXPECT_EQ(hands.detector.tracked_rois(), 0);
  EXPECT_EQ(hands.detector.skipped_rois(), 0);
  EXPECT_EQ(hands.detector.searched_rois(), 2 * static_cast<int>(rois_.size()));
  EXPECT_GE(Distinct(second.hands).size(), 2u);
}

TEST(HandTrackingOptions, NamesTheBadField) {
  HandTrackingOptions o;
  o.search_interval = 0;
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("search_interval"),
            std::string::npos);
  o = HandTrackingOptions{};
  o.roi_overlap = 1;
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("roi_overlap"), std::string::npos);
}

}  // namespace
}  // namespace tcap
