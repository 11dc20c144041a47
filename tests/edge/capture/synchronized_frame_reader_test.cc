#include "edge/capture/synchronized_frame_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "edge/capture/image_sequence_source.h"
#include "edge/capture/video_file_source.h"
#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

using testing_capture::CodedFrame;
using testing_capture::Decode;
using ::testing::HasSubstr;

const cv::Size kSize(testing_capture::kWidth, testing_capture::kHeight);

/// Camera 0: a 10-frame video; camera 1: 6 images, frame 2 damaged; camera 2: a 10-frame video.
std::vector<std::unique_ptr<FrameSource>> Rig(const testing_io::ScratchDir& dir) {
  testing_capture::WriteVideo(dir.Path("cam0.avi"), 10, 0);
  dir.Write("cam1/readme.txt", "");
  testing_capture::WriteImages(dir.Path("cam1"), 6, 1);
  dir.Write("cam1/frame_002.png", "damaged");
  testing_capture::WriteVideo(dir.Path("cam2.avi"), 10, 2);
  std::vector<std::unique_ptr<FrameSource>> sources;
  sources.push_back(std::make_unique<VideoFileSource>(dir.Path("cam0.avi")));
  sources.push_back(std::make_unique<ImageSequenceSource>(dir.Path("cam1")));
  sources.push_back(std::make_unique<VideoFileSource>(dir.Path("cam2.avi")));
  return sources;
}

TEST(SynchronizedFrameReader, GivesFrameTOfEveryCameraAndEmptySlotsWhereOneHasNone) {
  testing_io::ScratchDir dir;
  FrameReaderOptions options;
  options.expected_sizes = {kSize, kSize, kSize};
  SynchronizedFrameReader reader(Rig(dir), options);
  int t = 0;
  while (std::optional<SynchronizedFrame> frame = reader.Next()) {
    ASSERT_EQ(frame->index, t);
    ASSERT_EQ(frame->views.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      const FrameRead& v = frame->views[c];
      const bool absent = c == 1 && (t == 2 || t >= 6);
      if (absent) {
        EXPECT_TRUE(v.image.empty());
        EXPECT_EQ(v.status, t == 2 ? FrameStatus::kFailed : FrameStatus::kEnded) << "t " << t;
        EXPECT_THAT(v.reason, HasSubstr(dir.Path("cam1")));
      } else {
        ASSERT_EQ(v.status, FrameStatus::kOk) << "t " << t << " camera " << c << ": " << v.reason;
        EXPECT_EQ(Decode(v.image), std::make_pair(t, c)) << "t " << t;
      }
    }
    ++t;
  }
  EXPECT_EQ(t, 10);  // until the longest camera ends
  EXPECT_EQ(reader.stats()[0].delivered, 10);
  EXPECT_EQ(reader.stats()[0].ended_at, 10);
  EXPECT_EQ(reader.stats()[1].delivered, 5);
  EXPECT_EQ(reader.stats()[1].failed, 1);
  EXPECT_EQ(reader.stats()[1].ended_at, 6);
  EXPECT_FALSE(reader.Next().has_value());
}

TEST(SynchronizedFrameReader, StartsAndStopsWhereTheOptionsSay) {
  testing_io::ScratchDir dir;
  FrameReaderOptions options;
  options.first_frame = 4;
  options.max_frames = 3;
  SynchronizedFrameReader reader(Rig(dir), options);
  for (int t = 4; t < 7; ++t) {
    const std::optional<SynchronizedFrame> frame = reader.Next();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->index, t);
    EXPECT_EQ(Decode(frame->views[2].image), std::make_pair(t, 2));
  }
  EXPECT_FALSE(reader.Next().has_value());
}

TEST(SynchronizedFrameReader, AWrongSizeIsAnErrorNamingCameraSourceSizesAndFix) {
  testing_io::ScratchDir dir;
  FrameReaderOptions options;
  options.expected_sizes = {kSize, cv::Size(320, 240), cv::Size()};  // camera 2 unchecked
  const std::string message =
      testing::ErrorMessage<std::runtime_error>([&] { SynchronizedFrameReader r(Rig(dir), options); });
  EXPECT_THAT(message, HasSubstr("camera 1 (images " + dir.Path("cam1") + ")"));
  EXPECT_THAT(message, HasSubstr("160x120"));
  EXPECT_THAT(message, HasSubstr("320x240"));
  EXPECT_THAT(message, HasSubstr("re-calibrate"));
  EXPECT_THAT(message, HasSubstr("resize"));
}

TEST(SynchronizedFrameReader, ResizesToTheCalibratedSizeWhenAsked) {
  testing_io::ScratchDir dir;
  FrameReaderOptions options;
  options.expected_sizes = {cv::Size(320, 240), kSize, kSize};
  options.resize = true;
  SynchronizedFrameReader reader(Rig(dir), options);
  const std::optional<SynchronizedFrame> frame = reader.Next();
  ASSERT_TRUE(frame.has_value());
  ASSERT_EQ(frame->views[0].image.size(), cv::Size(320, 240));
  cv::Mat back;  // the coded blocks scaled with the frame: scale it back to read them
  cv::resize(frame->views[0].image, back, kSize, 0, 0, cv::INTER_AREA);
  EXPECT_EQ(Decode(back), std::make_pair(0, 0));
  EXPECT_EQ(reader.stats()[0].resized, 1);
  EXPECT_EQ(reader.stats()[1].resized, 0);
}

TEST(SynchronizedFrameReader, AFrameOfAnotherSizeMidSequenceIsDroppedOrResized) {
  testing_io::ScratchDir dir;
  testing_capture::WriteImages(dir.Path(""), 3, 5);
  ASSERT_TRUE(cv::imwrite(dir.Path("frame_001.png"), CodedFrame(1, 5, cv::Size(320, 240))));
  for (bool resize : {false, true}) {
    FrameReaderOptions options;
    options.expected_sizes = {kSize};
    options.resize = resize;
    std::vector<std::unique_ptr<FrameSource>> sources;
    sources.push_back(std::make_unique<ImageSequenceSource>(dir.Path("frame_%03d.png")));
    SynchronizedFrameReader reader(std::move(sources), options);
    reader.Next();
    const FrameRead odd = reader.Next()->views[0];
    if (resize) {
      ASSERT_EQ(odd.status, FrameStatus::kOk);
      EXPECT_EQ(odd.image.size(), kSize);
    } else {
      EXPECT_EQ(odd.status, FrameStatus::kWrongSize);
      EXPECT_THAT(odd.reason, HasSubstr("camera 0"));
      EXPECT_THAT(odd.reason, HasSubstr("frame 1 is 320x240"));
      EXPECT_EQ(reader.stats()[0].wrong_size, 1);
    }
    EXPECT_EQ(Decode(reader.Next()->views[0].image).first, 2);  // the camera goes on
  }
}

TEST(FrameReaderOptions, ValidateNamesTheField) {
  FrameReaderOptions o;
  o.first_frame = -1;
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("first_frame"));
  o = {};
  o.max_frames = -2;
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("max_frames"));
  o = {};
  o.expected_sizes = {cv::Size(640, 0)};
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { o.Validate(); }), HasSubstr("expected_sizes[0]"));
  testing_io::ScratchDir dir;
  o = {};
  o.expected_sizes = {kSize};
  EXPECT_THAT(testing::ErrorMessage<std::invalid_argument>([&] { SynchronizedFrameReader r(Rig(dir), o); }),
              HasSubstr("1 sizes for 3 cameras"));
  EXPECT_THROW(SynchronizedFrameReader({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
