// CameraPartSource: the hand and face backends of a camera edge, on the frames its
// CameraDetectionSource read (the group photo of group_photo.h, BODY_25 detections).

#include "edge/camera/camera_part_source.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "common/skeleton/layout.h"
#include "edge/capture/image_sequence_source.h"
#include "tests/edge/camera/group_photo.h"

namespace tcap {
namespace {

using namespace testing_camera;

TEST(CameraPartSource, ServesTheBackendsOnTheFrameTheDetectionsCameFrom) {
  TCAP_SKIP_WITHOUT_MODELS();
  const cv::Mat photo = GroupPhoto();
  ASSERT_FALSE(photo.empty());
  const auto dir = TempDir("camera_part_source");
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(cv::imwrite((dir / ("frame_00" + std::to_string(i) + ".png")).string(), photo));
  MoveNetBodyOptions body;
  body.model_dir = ModelDir();
  body.layout = "BODY25";
  std::ostringstream log;
  CameraDetectionSource frames(std::make_unique<ImageSequenceSource>(dir.string()),
                               std::make_unique<MoveNetBodyDetector>(body), Calibrated(kFrame), log);
  EXPECT_EQ(frames.layout().name, "BODY25");
  CameraPartOptions options;
  options.hand.model_dir = ModelDir();
  options.hand.hands = "lite";
  CameraPartSource parts(frames, 3, options);

  ViewFrame view;
  EXPECT_FALSE(parts.Prepare(0, &view).has_value()) << "frame 0 was not read yet";
  const std::optional<ViewDetections> detections = frames.Detect(0);
  ASSERT_TRUE(detections.has_value());
  ASSERT_EQ(detections->candidates.size(), 25u);
  ASSERT_FALSE(detections->candidates[Body25Layout().JointIndex("Neck")].empty()) << "BODY_25 necks from COCO shoulders";
  const std::optional<PartBackends> backends = parts.Prepare(0, &view);
  ASSERT_TRUE(backends.has_value());
  ASSERT_NE(view.image, nullptr);
  EXPECT_EQ(view.view, 3);
  EXPECT_EQ(view.image->size(), photo.size());
  ASSERT_NE(backends->faces, nullptr);
  ASSERT_NE(backends->hands, nullptr);
  ASSERT_NE(backends->hand_keypoints, nullptr);
  ASSERT_NE(backends->hand_regressor, nullptr);

  // The face backend finds a face in a head RoI around the first person's nose.
  const auto& noses = detections->candidates[Body25Layout().JointIndex("Nose")];
  ASSERT_FALSE(noses.empty());
  const Eigen::Vector2d nose = noses.front().pixel;
  const PixelBox head{nose.x() - 30, nose.y() - 30, 60, 60};
  const std::optional<FaceDetection> face = backends->faces->Detect(view, head);
  ASSERT_TRUE(face.has_value());
  EXPECT_EQ(face->landmarks.cols(), 68);

  // Only the last few frames' images are kept.
  for (int f = 1; f <= CameraDetectionSource::kKeptImages; ++f) ASSERT_TRUE(frames.Detect(f).has_value());
  EXPECT_FALSE(parts.Prepare(0, &view).has_value());
  EXPECT_TRUE(parts.Prepare(CameraDetectionSource::kKeptImages, &view).has_value());

  // Two consecutive frames: hands found in the first are tracked into the second, and the
  // wrist RoIs where none was found are not searched again at once (search_interval 2).
  std::vector<PixelBox> rois;
  for (const char* wrist : {"LWrist", "RWrist"}) {
    for (const auto& c : detections->candidates[Body25Layout().JointIndex(wrist)])
      rois.push_back({c.pixel.x() - 60, c.pixel.y() - 60, 120, 120});
  }
  ASSERT_GE(rois.size(), 4u);
  const int first = CameraDetectionSource::kKeptImages - 1;
  int hands_found = 0;
  for (const int frame : {first, first + 1}) {
    const std::optional<PartBackends> b = parts.Prepare(frame, &view);
    ASSERT_TRUE(b.has_value());
    for (const PixelBox& roi : rois) {
      for (const DetectedBox& box : b->hands->Detect(view, roi))
        hands_found += frame == first && b->hand_keypoints->DetectInBox(view, box)(2, 0) > 0;
    }
  }
  ASSERT_GE(hands_found, 1);
  const CameraPartTracking t = parts.tracking();
  EXPECT_EQ(t.hand_rois_searched, static_cast<int>(rois.size())) << "every RoI searched in the first frame only";
  EXPECT_GE(t.hand_rois_tracked, 1);
  EXPECT_EQ(t.hand_rois_tracked + t.hand_rois_skipped, static_cast<int>(rois.size()));
  EXPECT_EQ(t.face_hog_runs, 1);  // the face above
}

TEST(CameraPartSource, InvalidOptionsNameTheField) {
  CameraPartOptions options;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options.hand.model_dir = "x";
  options.hand.hands = "medium";
  try {
    options.Validate();
    ADD_FAILURE() << "hands = medium was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("HandBackendOptions.hands"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tcap
