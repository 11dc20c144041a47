// The rule that maps a camera's frames to its calibrated image: exact, a crop of a few
// pixels (pixel coordinates kept), a scale at the same aspect ratio, or a refusal with the fix.
#include "edge/capture/frame_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tcap {
namespace {

using ::testing::HasSubstr;

TEST(FrameFit, TheCalibratedSizeIsExact) {
  const FrameFit fit = FitFramesToCalibration("cam0", "video a.mp4", {640, 480}, {640, 480});
  EXPECT_EQ(fit.rule, FrameSizeRule::kExact);
  EXPECT_STREQ(FrameSizeRuleName(fit.rule), "exact");
}

// The shared phones: 1080 x 1920 video of a sensor calibrated at 1088 x 1920.
TEST(FrameFit, AFewPixelsNarrowerIsACropAndKeepsPixelCoordinates) {
  const FrameFit fit = FitFramesToCalibration("cam01", "video cam01.mp4", {1080, 1920}, {1088, 1920});
  EXPECT_EQ(fit.rule, FrameSizeRule::kCrop);
  EXPECT_THAT(fit.explanation, HasSubstr("cam01"));
  EXPECT_THAT(fit.explanation, HasSubstr("1080x1920"));
  EXPECT_THAT(fit.explanation, HasSubstr("1088x1920"));
  EXPECT_THAT(fit.explanation, HasSubstr("8 fewer columns at the right"));
  const cv::Mat frame(1920, 1080, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat used = ApplyFrameFit(fit, frame);
  EXPECT_EQ(used.size(), frame.size());
  EXPECT_EQ(used.data, frame.data);  // as it is: not copied, not moved
  // Larger by a block works too (an encoder's padding).
  EXPECT_EQ(FitFramesToCalibration("c", "v", {1920, 1088}, {1920, 1080}).rule, FrameSizeRule::kCrop);
}

TEST(FrameFit, TheSameAspectRatioAtHalfTheResolutionIsScaledToTheCalibration) {
  const FrameFit fit = FitFramesToCalibration("cam2", "video b.mp4", {960, 540}, {1920, 1080});
  EXPECT_EQ(fit.rule, FrameSizeRule::kScale);
  cv::Mat frame(540, 960, CV_8UC1, cv::Scalar(0));
  frame(cv::Rect(100, 50, 20, 10)).setTo(255);  // a block at (100, 50) .. (120, 60)
  const cv::Mat used = ApplyFrameFit(fit, frame);
  ASSERT_EQ(used.size(), cv::Size(1920, 1080));
  EXPECT_EQ(used.at<uint8_t>(110, 220), 255);  // its centre, in calibrated pixels
  EXPECT_EQ(used.at<uint8_t>(40, 180), 0);
}

TEST(FrameFit, OtherSizesAreRefusedNamingCameraSizesAndTheFix) {
  try {
    FitFramesToCalibration("cam3", "video c.mp4", {640, 480}, {1280, 720});
    FAIL() << "4:3 frames were fitted to a 16:9 calibration";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cam3"));
    EXPECT_THAT(e.what(), HasSubstr("640x480"));
    EXPECT_THAT(e.what(), HasSubstr("1280x720"));
    EXPECT_THAT(e.what(), HasSubstr("calibration made at the video's resolution"));
  }
  try {
    FitFramesToCalibration("cam4", "video d.mp4", {1920, 1088}, {1088, 1920});
    FAIL() << "turned frames were accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("turned by 90 degrees"));
  }
}

}  // namespace
}  // namespace tcap
