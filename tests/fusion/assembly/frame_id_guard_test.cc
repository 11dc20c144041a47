// Frame-id plausibility: ids far from the rig's frame are outside, one camera never moves
// the window, a majority of cameras that agree does.
#include "fusion/assembly/frame_id_guard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap {
namespace {

FrameIdGuardOptions Options(int64_t away, int jump_after) {
  FrameIdGuardOptions o;
  o.max_frames_away = away;
  o.jump_after = jump_after;
  return o;
}

TEST(FrameIdGuard, EveryIdIsInsideBeforeTheFirstFrameAndNearOnesAfter) {
  FrameIdGuard guard(3, Options(100, 3));
  EXPECT_TRUE(guard.Inside(0, 2147483647, -1));
  EXPECT_TRUE(guard.Inside(0, 150, 50));
  EXPECT_TRUE(guard.Inside(0, 0, 50));
  EXPECT_FALSE(guard.Inside(0, 151, 50));
  EXPECT_FALSE(guard.Inside(0, 2147483647, 50));
  EXPECT_FALSE(guard.Near(200, 50));
  EXPECT_TRUE(guard.Near(-50, 50));
}

TEST(FrameIdGuard, OneCameraAloneNeverMovesTheWindow) {
  FrameIdGuard guard(3, Options(100, 3));
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(guard.Inside(1, 2147483647, 10));
    EXPECT_FALSE(guard.Jump().has_value());
  }
}

TEST(FrameIdGuard, AMajorityOfCamerasInARowMovesItToTheirLowestId) {
  FrameIdGuard guard(5, Options(100, 2));
  // Cameras 0, 1 and 2 jumped to ~5000; 3 and 4 are silent.
  for (int round = 0; round < 2; ++round)
    for (int c = 0; c < 3; ++c) {
      EXPECT_FALSE(guard.Inside(c, 5000 + c + round, 10));
      const auto jump = guard.Jump();
      if (round == 1 && c == 2) {
        ASSERT_TRUE(jump.has_value());
        EXPECT_EQ(*jump, 5001);  // the lowest latest id of the agreeing cameras
      } else {
        EXPECT_FALSE(jump.has_value());
      }
    }
  // The streaks restart after a jump.
  EXPECT_FALSE(guard.Inside(0, 9000, 10));
  EXPECT_FALSE(guard.Jump().has_value());
}

TEST(FrameIdGuard, AnInsideSampleEndsTheCamerasStreak) {
  FrameIdGuard guard(2, Options(100, 2));
  EXPECT_FALSE(guard.Inside(0, 900, 10));
  EXPECT_FALSE(guard.Inside(1, 900, 10));
  EXPECT_TRUE(guard.Inside(0, 11, 10));  // camera 0 is back on the rig's clock
  EXPECT_FALSE(guard.Inside(1, 901, 10));
  EXPECT_FALSE(guard.Jump().has_value());  // only camera 1 has a streak of 2: no majority of 2
}

TEST(FrameIdGuard, InvalidOptionsAreRefusedByName) {
  EXPECT_THROW(FrameIdGuard(0, Options(100, 3)), std::invalid_argument);
  try {
    FrameIdGuard(2, Options(0, 3));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_frames_away"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcap
