#include "edge/capture/video_file_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

using testing_capture::Decode;
using ::testing::HasSubstr;

TEST(VideoFileSource, GivesEachFrameAtItsIndexInAnyOrder) {
  testing_io::ScratchDir dir;
  const std::string path = dir.Path("cam.avi");
  testing_capture::WriteVideo(path, 12, 3);
  VideoFileSource video(path);
  EXPECT_EQ(video.FrameCount(), 12);
  EXPECT_EQ(video.ImageSize(), cv::Size(testing_capture::kWidth, testing_capture::kHeight));
  EXPECT_EQ(video.Name(), "video " + path);
  for (int i : {0, 1, 2, 5, 6, 11, 3, 0, 7}) {  // forward, skipping ahead and going back
    const FrameRead read = video.Read(i);
    ASSERT_EQ(read.status, FrameStatus::kOk) << read.reason;
    EXPECT_EQ(Decode(read.image), std::make_pair(i, 3)) << "frame " << i;
  }
  const FrameRead past = video.Read(12);
  EXPECT_EQ(past.status, FrameStatus::kEnded);
  EXPECT_TRUE(past.image.empty());
  EXPECT_EQ(video.Read(4).status, FrameStatus::kOk);  // still readable after the end
}

TEST(VideoFileSource, ATruncatedFileGivesItsFramesThenFailuresUntilTheDeclaredCount) {
  testing_io::ScratchDir dir;
  const std::string path = dir.Path("cut.avi");
  testing_capture::WriteVideo(path, 20, 0);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);  // as a copy cut short leaves it
  VideoFileSource video(path);
  ASSERT_EQ(video.FrameCount(), 20);  // the AVI header still declares 20
  int ok = 0;
  while (ok < 20 && video.Read(ok).status == FrameStatus::kOk) ++ok;
  EXPECT_GE(ok, 5);
  EXPECT_LT(ok, 15);
  for (int i = 0; i < ok; ++i) EXPECT_EQ(Decode(video.Read(i).image).first, i);
  const FrameRead lost = video.Read(ok + 1);
  EXPECT_EQ(lost.status, FrameStatus::kFailed);
  EXPECT_THAT(lost.reason, HasSubstr(path));
  EXPECT_THAT(lost.reason, HasSubstr("truncated or damaged"));
  EXPECT_EQ(video.Read(20).status, FrameStatus::kEnded);
}

TEST(VideoFileSource, MissingOrUnreadableFilesNameThePath) {
  testing_io::ScratchDir dir;
  const std::string missing = dir.Path("nope.avi");
  std::string message = testing::ErrorMessage<std::runtime_error>([&] { VideoFileSource v(missing); });
  EXPECT_THAT(message, HasSubstr(missing));
  EXPECT_THAT(message, HasSubstr("does not exist"));

  const std::string junk = dir.Write("junk.avi", "RIFF but not really a video");
  message = testing::ErrorMessage<std::runtime_error>([&] { VideoFileSource v(junk); });
  EXPECT_THAT(message, HasSubstr(junk));
  EXPECT_THAT(message, HasSubstr("ffprobe"));
  EXPECT_THROW(VideoFileSource(dir.Path("")), std::runtime_error);  // a folder is not a video
}

}  // namespace
}  // namespace tcap
