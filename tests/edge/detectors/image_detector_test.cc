// ImageDetector on the real photos @vladmandic/human ships, with the imported models.
// Skipped, saying why, when either folder is absent.
#include "edge/detectors/image_detector.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include "tests/support/error_message.h"
#include "tests/edge/detectors/real_assets.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

// Two women of samples.jpg's group photo, head to feet (the crop tcap bench detectors times).
const cv::Rect kTwoPeople(230, 420, 330, 738);
// samples.jpg is a strip of eight thumbnails above a group photo (rows 196 on).
const cv::Rect kGroupPhoto(0, 196, 1280, 962);

cv::Mat Sample(const cv::Rect& part) {
  const cv::Mat image = cv::imread((testing::Assets() / "samples.jpg").string());
  return image.empty() ? image : image(part).clone();
}

ImageDetectorOptions Options(const std::string& body = "256") {
  ImageDetectorOptions o;
  o.model_dir = testing::ModelDir();
  o.body = body;
  return o;
}

bool Inside(const Eigen::Vector2d& q, const PixelBox& b, double slack) {
  return q.x() >= b.x - slack && q.x() <= b.x + b.width + slack && q.y() >= b.y - slack &&
         q.y() <= b.y + b.height + slack;
}

PixelBox BodyBox(const MoveNetPerson& p, double grow) {
  const Eigen::Vector2d size = p.box.tail<2>() - p.box.head<2>();
  return {p.box(0) - grow * size.x(), p.box(1) - grow * size.y(), (1 + 2 * grow) * size.x(), (1 + 2 * grow) * size.y()};
}

// What every detection must satisfy, whatever the photo.
void ExpectConsistent(const ImageDetections& found, const ImageDetectorOptions& o) {
  for (const ImagePerson& p : found.people) {
    const PixelBox body = BodyBox(p.body, 0.2);
    for (int k = 0; k < 17; ++k) {
      if (p.body.keypoints(2, k) >= 0.3) {
        EXPECT_TRUE(Inside(p.body.keypoints.col(k).head<2>(), body, 0)) << k;
      }
    }
    for (const ImageHand& h : p.hands) {
      EXPECT_GE(h.hand_score, o.hand.min_hand_score);
      ASSERT_EQ(h.keypoints.cols(), 21);
      // The keypoints lie in the (possibly turned) square the landmark network saw.
      const double half_diagonal = std::max(h.box.width, h.box.height) * 1.3 / std::sqrt(2.0);
      const Eigen::Vector2d centre(h.box.x + h.box.width / 2, h.box.y + h.box.height / 2);
      for (int k = 0; k < 21; ++k) EXPECT_LE((h.keypoints.col(k).head<2>() - centre).norm(), half_diagonal + 1) << k;
      // The hand hangs from one of this person's RoIs.
      EXPECT_TRUE((p.hand_rois[0] && IntersectionArea(h.box, *p.hand_rois[0]) > 0) ||
                  (p.hand_rois[1] && IntersectionArea(h.box, *p.hand_rois[1]) > 0));
    }
    if (p.face) {
      ASSERT_TRUE(p.head_roi.has_value());
      ASSERT_EQ(p.face->landmarks.cols(), 68);
      // dlib searches the head RoI grown by DlibFaceOptions::roi_margin on each side.
      const double slack = o.face.roi_margin * p.head_roi->width;
      for (int k = 0; k < 68; ++k) {
        if (p.face->landmarks(2, k) > 0) {
          EXPECT_TRUE(Inside(p.face->landmarks.col(k).head<2>(), *p.head_roi, slack)) << k;
        }
      }
    }
  }
  const DetectorTimings& t = found.timings;
  EXPECT_GT(t.body_ms, 0);
  EXPECT_GE(t.total_ms, t.body_ms + t.palm_ms + t.hand_landmark_ms + t.hand_fit_ms + t.face_ms);
}

TEST(ImageDetector, FindsBothPeopleTheirHeadsAndFaces) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const cv::Mat image = Sample(kTwoPeople);
  ASSERT_FALSE(image.empty());
  const ImageDetectorOptions o = Options();
  ImageDetector detector(o);
  const ImageDetections found = detector.Detect(image);
  ASSERT_EQ(found.people.size(), 2u);
  int faces = 0, rois = 0;
  for (const ImagePerson& p : found.people) {
    faces += p.face.has_value();
    rois += p.hand_rois[0].has_value() + p.hand_rois[1].has_value();
  }
  EXPECT_EQ(faces, 2);
  EXPECT_EQ(rois, 4) << "both people's wrists are in view";
  ExpectConsistent(found, o);
  // One of the two holds her left hand open in front of her (image left, person 0).
  int left_hands = 0;
  for (const ImagePerson& p : found.people)
    for (const ImageHand& h : p.hands) left_hands += h.side == BodyPart::kLeftHand;
  EXPECT_GE(left_hands, 1);
}

TEST(ImageDetector, WithoutThePalmDetectorTheWristRoiIsTheHandBox) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const cv::Mat image = Sample(kTwoPeople);
  ASSERT_FALSE(image.empty());
  ImageDetectorOptions o = Options();
  o.hand.palm_detector = false;
  o.faces = false;
  const ImageDetections found = ImageDetector(o).Detect(image);
  ASSERT_EQ(found.people.size(), 2u);
  EXPECT_EQ(found.timings.palm_ms, 0);
  EXPECT_GT(found.timings.hand_landmark_ms, 0) << "every wrist RoI still runs the hand network";
  for (const ImagePerson& p : found.people) {
    for (const ImageHand& h : p.hands) {
      EXPECT_EQ(h.palm_score, 0);
      const bool is_a_roi = [&] {
        for (const auto& roi : p.hand_rois)
          if (roi && roi->x == h.box.x && roi->y == h.box.y && roi->width == h.box.width) return true;
        return false;
      }();
      EXPECT_TRUE(is_a_roi);
    }
  }
  ExpectConsistent(found, o);
}

TEST(ImageDetector, FindsHandsInTheGroupPhoto) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const cv::Mat image = Sample(kGroupPhoto);
  ImageDetectorOptions o = Options("384x640");
  o.faces = false;
  const ImageDetections found = ImageDetector(o).Detect(image);
  EXPECT_GE(found.people.size(), 4u);
  EXPECT_LE(found.people.size(), 6u);
  size_t hands = 0;
  for (const ImagePerson& p : found.people) {
    hands += p.hands.size();
    EXPECT_FALSE(p.face.has_value()) << "faces are off";
  }
  EXPECT_GE(hands, 1u);
  EXPECT_LE(hands, 2 * found.people.size()) << "duplicates are removed";
  EXPECT_EQ(found.timings.face_ms, 0);
  ExpectConsistent(found, o);
}

// Calls as frames of a video: tracking keeps the hands and faces of the first frame (the
// image does not change) with fewer passes: no palm search where a hand is tracked, and
// empty RoIs searched every second frame.
TEST(ImageDetector, VideoFramesKeepTheFirstFramesHandsAndFacesWithFewerPasses) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  const cv::Mat image = Sample(kGroupPhoto);
  ImageDetectorOptions o = Options("384x640");
  o.hand.hands = "lite";
  ImageDetector video(o);
  const ImageDetections first = video.Detect(image);
  auto hands_of = [](const ImageDetections& d) {
    std::vector<Eigen::Vector2d> wrists;
    for (const ImagePerson& p : d.people)
      for (const ImageHand& h : p.hands) wrists.push_back(h.keypoints.col(0).head<2>());
    return wrists;
  };
  auto faces_of = [](const ImageDetections& d) {
    int n = 0;
    for (const ImagePerson& p : d.people) n += p.face.has_value();
    return n;
  };
  const std::vector<Eigen::Vector2d> hands0 = hands_of(first);
  ASSERT_GE(hands0.size(), 2u);
  int palm_passes = 0, hand_passes = 0;
  for (int frame = 1; frame <= 4; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const ImageDetections next = video.Detect(image);
    ExpectConsistent(next, o);
    EXPECT_EQ(next.people.size(), first.people.size());
    EXPECT_EQ(faces_of(next), faces_of(first));
    const std::vector<Eigen::Vector2d> hands = hands_of(next);
    EXPECT_EQ(hands.size(), hands0.size());
    for (const Eigen::Vector2d& w : hands0) {
      EXPECT_TRUE(std::any_of(hands.begin(), hands.end(), [&](const Eigen::Vector2d& v) { return (v - w).norm() < 15; }))
          << "the hand at (" << w.x() << ", " << w.y() << ") is lost";
    }
    palm_passes += next.timings.palm_passes;
    hand_passes += next.timings.hand_passes;
  }
  std::cout << "first frame: " << first.timings.palm_passes << " palm and " << first.timings.hand_passes
            << " hand passes; frames 1-4: " << palm_passes / 4.0 << " and " << hand_passes / 4.0 << " per frame\n";
  EXPECT_LE(2 * palm_passes, 4 * first.timings.palm_passes) << "at most half the palm searches";
  EXPECT_LT(hand_passes, 4 * first.timings.hand_passes);
}

TEST(ImageDetector, OptionsAndMissingModelsAreReported) {
  ImageDetectorOptions o = Options();
  o.body = "320";
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("body"), std::string::npos);
  o = Options();
  o.hand.hands = "heavy";
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("hands"), std::string::npos);
  o = Options();
  o.model_dir = "";
  EXPECT_NE(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }).find("model_dir"), std::string::npos);
  o = Options();
  o.model_dir = (fs::path(::testing::TempDir()) / "no_models_here").string();
  const std::string message = testing::ErrorMessage<std::runtime_error>([&] { ImageDetector detector(o); });
  EXPECT_NE(message.find(o.model_dir), std::string::npos) << message;
  EXPECT_NE(message.find("fetch_models.sh"), std::string::npos) << message;
}

TEST(ImageDetector, RejectsAnEmptyImage) {
  TCAP_SKIP_WITHOUT_REAL_MODELS();
  ImageDetectorOptions o = Options();
  o.faces = false;
  ImageDetector detector(o);
  EXPECT_THROW(detector.Detect(cv::Mat()), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
