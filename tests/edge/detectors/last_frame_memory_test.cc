#include "edge/detectors/last_frame_memory.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

ViewFrame At(int frame, int view = 0) { return ViewFrame{frame, view, nullptr}; }

TEST(LastFrameMemory, GivesTheFrameBeforePerView) {
  LastFrameMemory<int> memory;
  EXPECT_TRUE(memory.Previous(At(0)).empty());
  memory.Record(At(4), 1);
  memory.Record(At(4), 2);
  memory.Record(At(4, 1), 9);
  EXPECT_EQ(memory.Previous(At(5)), (std::vector<int>{1, 2}));
  EXPECT_EQ(memory.Previous(At(5, 1)), (std::vector<int>{9}));
  EXPECT_TRUE(memory.Previous(At(4)).empty()) << "frame 3 was not seen";
  // Recording frame 5 keeps frame 4 readable for the rest of frame 5.
  memory.Record(At(5), 3);
  EXPECT_EQ(memory.Previous(At(5)), (std::vector<int>{1, 2}));
  EXPECT_EQ(memory.Previous(At(6)), (std::vector<int>{3}));
}

TEST(LastFrameMemory, ASkippedFrameTracksNothingAndOldFramesAreIgnored) {
  LastFrameMemory<int> memory;
  memory.Record(At(1), 1);
  EXPECT_TRUE(memory.Previous(At(3)).empty()) << "frame 2 was skipped";
  memory.Record(At(3), 3);
  memory.Record(At(2), 2);  // older than the last frame recorded: ignored
  EXPECT_EQ(memory.Previous(At(4)), (std::vector<int>{3}));
  EXPECT_TRUE(memory.Previous(At(3)).empty()) << "frame 2 was never recorded";
}

}  // namespace
}  // namespace tcap
