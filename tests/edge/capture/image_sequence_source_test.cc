#include "edge/capture/image_sequence_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/error_message.h"
#include "tests/support/io_test_util.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

using testing_capture::CodedFrame;
using testing_capture::Decode;
using ::testing::HasSubstr;

TEST(ImageSequenceSource, AFolderGivesItsImagesInNameOrder) {
  testing_io::ScratchDir dir;
  // Written out of order, in two formats, next to files that are not images.
  for (const char* name : {"f4.jpg", "f0.jpg", "f3.PNG", "f1.PNG", "f2.jpg"}) {
    ASSERT_TRUE(cv::imwrite(dir.Path(name), CodedFrame(name[1] - '0', 7)));
  }
  dir.Write("notes.txt", "not a frame");
  dir.Write("sub/f9.png", "in a sub-folder: not listed");
  ImageSequenceSource images(dir.Path(""));
  ASSERT_EQ(images.FrameCount(), 5);
  EXPECT_EQ(images.ImageSize(), cv::Size(testing_capture::kWidth, testing_capture::kHeight));
  for (int i : {0, 1, 2, 3, 4, 2}) {
    const FrameRead read = images.Read(i);
    ASSERT_EQ(read.status, FrameStatus::kOk) << read.reason;
    EXPECT_EQ(Decode(read.image), std::make_pair(i, 7));
  }
  EXPECT_EQ(images.Read(5).status, FrameStatus::kEnded);
}

TEST(ImageSequenceSource, APatternNumbersFromZeroOrOneUpToTheFirstGap) {
  testing_io::ScratchDir dir;
  for (int n : {1, 2, 3, 5}) ASSERT_TRUE(cv::imwrite(dir.Path(std::to_string(1000 + n).substr(1) + ".png"), CodedFrame(n, 0)));
  ImageSequenceSource images(dir.Path("%03d.png"));
  ASSERT_EQ(images.FrameCount(), 3);  // 001..003; 005 is past the gap
  EXPECT_EQ(images.File(0), dir.Path("001.png"));
  EXPECT_EQ(Decode(images.Read(2).image).first, 3);
  EXPECT_EQ(images.Read(3).status, FrameStatus::kEnded);
}

TEST(ImageSequenceSource, AnImageThatDoesNotDecodeFailsAloneNamingTheFile) {
  testing_io::ScratchDir dir;
  testing_capture::WriteImages(dir.Path(""), 4, 1);
  dir.Write("frame_002.png", "damaged");
  ImageSequenceSource images(dir.Path("frame_%03d.png"));
  const FrameRead bad = images.Read(2);
  EXPECT_EQ(bad.status, FrameStatus::kFailed);
  EXPECT_THAT(bad.reason, HasSubstr(dir.Path("frame_002.png")));
  EXPECT_EQ(Decode(images.Read(3).image).first, 3);
}

TEST(ImageSequenceSource, MissingEmptyOrBadInputsNameThePath) {
  testing_io::ScratchDir dir;
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { ImageSequenceSource s(dir.Path("absent")); }),
              HasSubstr(dir.Path("absent") + " does not exist"));
  dir.Write("empty/readme.txt", "no images");
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { ImageSequenceSource s(dir.Path("empty")); }),
              HasSubstr("holds no images"));
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { ImageSequenceSource s(dir.Path("absent/%04d.jpg")); }),
              HasSubstr(dir.Path("absent")));
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { ImageSequenceSource s(dir.Path("empty/%04d.jpg")); }),
              HasSubstr(dir.Path("empty/0000.jpg")));
  EXPECT_THROW(ImageSequenceSource(dir.Path("%s.jpg")), std::invalid_argument);
  EXPECT_THROW(ImageSequenceSource(dir.Path("%d_%d.jpg")), std::invalid_argument);
  dir.Write("bad/0.png", "damaged first image");
  EXPECT_THAT(testing::ErrorMessage<std::runtime_error>([&] { ImageSequenceSource s(dir.Path("bad")); }),
              HasSubstr(dir.Path("bad/0.png")));
}

}  // namespace
}  // namespace tcap
