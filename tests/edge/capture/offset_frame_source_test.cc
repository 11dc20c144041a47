// A camera's frames shifted in time: rig frame f is the input's frame f + offset.
#include "edge/capture/offset_frame_source.h"

#include <gtest/gtest.h>

#include "tests/support/io_test_util.h"
#include "tests/edge/capture/coded_frames.h"

namespace tcap {
namespace {

TEST(OffsetFrameSource, FrameFIsTheInputsFramePlusTheOffset) {
  testing_io::ScratchDir dir;
  testing_capture::WriteImages(dir.Path(""), 6, 3);
  OffsetFrameSource source(OpenFrameSource(dir.Path("")), 2);
  ASSERT_EQ(source.FrameCount(), 4);
  for (int f = 0; f < 4; ++f) {
    const FrameRead read = source.Read(f);
    ASSERT_EQ(read.status, FrameStatus::kOk) << read.reason;
    EXPECT_EQ(testing_capture::Decode(read.image), std::make_pair(f + 2, 3));  // the frame's own number
  }
  EXPECT_EQ(source.Read(4).status, FrameStatus::kEnded);
  EXPECT_NE(source.Name().find("from frame 2"), std::string::npos);
}

TEST(OffsetFrameSource, AnOffsetPastTheEndLeavesNoFramesAndANegativeOneIsRefused) {
  testing_io::ScratchDir dir;
  testing_capture::WriteImages(dir.Path(""), 3, 0);
  EXPECT_EQ(OffsetFrameSource(OpenFrameSource(dir.Path("")), 5).FrameCount(), 0);
  EXPECT_THROW(OffsetFrameSource(OpenFrameSource(dir.Path("")), -1), std::invalid_argument);
  EXPECT_THROW(OffsetFrameSource(nullptr, 0), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
