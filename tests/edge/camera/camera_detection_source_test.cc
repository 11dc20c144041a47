// CameraDetectionSource on real frames: a video and an image folder made from the group
// photo (group_photo.h), through the imported MoveNet model.
#include "edge/camera/camera_detection_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "edge/capture/image_sequence_source.h"
#include "edge/capture/video_file_source.h"
#include "tests/edge/camera/group_photo.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace testing_camera;

std::unique_ptr<MoveNetBodyDetector> Detector() {
  MoveNetBodyOptions o;
  o.model_dir = ModelDir();
  return std::make_unique<MoveNetBodyDetector>(o);
}

// People in COCO-17 detections: MoveNet gives one candidate per person and joint, so the
// shoulders (seen on everyone standing in the photo) count them.
size_t People(const ViewDetections& d) {
  const int left_shoulder = Coco17Layout().JointIndex("LShoulder");
  size_t n = 0;
  for (const JointCandidate& c : d.candidates.at(static_cast<size_t>(left_shoulder))) n += c.score >= 0.3;
  return n;
}

TEST(CameraDetectionSource, FindsThePeopleOfEveryFrameOfAVideoInFullImagePixels) {
  TCAP_SKIP_WITHOUT_MODELS();
  const cv::Mat photo = GroupPhoto();
  ASSERT_FALSE(photo.empty());
  const fs::path video = TempDir("tcap_camera_video") / "cam0.avi";
  {
    cv::VideoWriter writer(video.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, kFrame);
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 3; ++i) writer.write(photo);
  }
  std::ostringstream log;
  CameraDetectionSource source(std::make_unique<VideoFileSource>(video.string()), Detector(), Calibrated(kFrame), log);
  ASSERT_EQ(source.FrameCount(), 3);
  EXPECT_EQ(&source.layout(), &Coco17Layout());
  for (int f = 0; f < 3; ++f) {
    const std::optional<ViewDetections> d = source.Detect(f);
    ASSERT_TRUE(d.has_value()) << "frame " << f << ": " << log.str();
    EXPECT_FALSE(DetectionsShapeError(*d, Coco17Layout()).has_value());
    EXPECT_GE(People(*d), 2u) << "frame " << f;
    for (const auto& joint : d->candidates)
      for (const JointCandidate& c : joint) {
        // Full-frame pixels, not the network's letterboxed input.
        EXPECT_TRUE(c.pixel.x() >= -1 && c.pixel.x() <= kFrame.width + 1 && c.pixel.y() >= -1 &&
                    c.pixel.y() <= kFrame.height + 1);
      }
  }
  EXPECT_FALSE(source.Detect(3).has_value());  // past the end: not a skipped frame
  EXPECT_EQ(source.skips().failed + source.skips().wrong_size, 0);
  EXPECT_EQ(source.detect_latency().count, 3u);
  EXPECT_EQ(log.str(), "");
}

TEST(CameraDetectionSource, SkipsAndCountsADamagedOrWrongSizeFrameAndDetectsTheRest) {
  TCAP_SKIP_WITHOUT_MODELS();
  const cv::Mat photo = GroupPhoto();
  ASSERT_FALSE(photo.empty());
  const fs::path dir = TempDir("tcap_camera_images");
  WriteImagesWithBadFrames(dir, photo);
  std::ostringstream log;
  CameraDetectionSource source(std::make_unique<ImageSequenceSource>(dir.string()), Detector(), Calibrated(kFrame),
                               log);
  // The known answer: the detector on the photo itself (PNG is lossless).
  const ViewDetections expected = Detector()->Detect(photo).detections;
  ASSERT_GE(People(expected), 2u);
  for (int f : {0, 1, 2, 3, 4}) {
    const std::optional<ViewDetections> d = source.Detect(f);
    if (f == 2 || f == 3) {
      EXPECT_FALSE(d.has_value()) << "frame " << f;
      continue;
    }
    ASSERT_TRUE(d.has_value()) << "frame " << f;
    ASSERT_EQ(d->candidates.size(), expected.candidates.size());
    for (size_t j = 0; j < expected.candidates.size(); ++j) {
      ASSERT_EQ(d->candidates[j].size(), expected.candidates[j].size());
      for (size_t i = 0; i < expected.candidates[j].size(); ++i)
        EXPECT_LT((d->candidates[j][i].pixel - expected.candidates[j][i].pixel).norm(), 1e-6);
    }
  }
  EXPECT_EQ(source.skips().failed, 1);
  EXPECT_EQ(source.skips().wrong_size, 1);
  EXPECT_EQ(source.detect_latency().count, 3u);
  EXPECT_THAT(log.str(), HasSubstr("skipping frame 2 (failed)"));
  EXPECT_THAT(log.str(), HasSubstr("skipping frame 3 (wrong size)"));
  EXPECT_THAT(log.str(), HasSubstr("320x240"));
}

TEST(CameraDetectionSource, FramesOfAnotherSizeThanTheCalibrationAreRefusedNamingBoth) {
  TCAP_SKIP_WITHOUT_MODELS();
  const cv::Mat photo = GroupPhoto();
  ASSERT_FALSE(photo.empty());
  const fs::path dir = TempDir("tcap_camera_size");
  ASSERT_TRUE(cv::imwrite((dir / "frame_000.png").string(), photo));
  std::ostringstream log;
  try {
    CameraDetectionSource(std::make_unique<ImageSequenceSource>(dir.string()), Detector(), Calibrated({1280, 720}),
                          log);
    FAIL() << "a 640x480 source with a 1280x720 calibration was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("640x480"));
    EXPECT_THAT(e.what(), HasSubstr("1280x720"));
    EXPECT_THAT(e.what(), HasSubstr("cam0"));
  }
}

}  // namespace
}  // namespace tcap
