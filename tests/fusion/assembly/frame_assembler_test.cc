// Frame assembly: complete frames at once, deadlines for late views, dead cameras dropped
// and re-admitted, bad samples rejected and counted.
#include "fusion/assembly/frame_assembler.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

using Clock = FrameAssembler::Clock;
using std::chrono::milliseconds;

ViewDetections Sample(double x = 10) {
  ViewDetections d = ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count());
  d.candidates[1].push_back({Eigen::Vector2d(x, 20), 0.9, {}});  // one neck candidate
  for (int k = 0; k < Body25Layout().limb_count(); ++k) {
    const auto [a, b] = Body25Layout().limbs[k];
    d.pafs[k] = Eigen::MatrixXd::Zero(d.candidates[a].size(), d.candidates[b].size());
  }
  return d;
}

FrameAssemblerOptions Options(int cameras) {
  FrameAssemblerOptions o;
  o.camera_count = cameras;
  o.deadline_ms = 40;
  o.drop_after_missed = 3;
  return o;
}

TEST(FrameAssembler, CompleteFrameIsReadyAtOnceWithEveryView) {
  FrameAssembler a(Options(3), Body25Layout());
  const auto t0 = Clock::now();
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a.Add(c, 0, Sample(c), t0), SampleVerdict::kAccepted);
  const auto frames = a.Poll(t0);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].complete);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(frames[0].present[c]);
    EXPECT_EQ(frames[0].views[c].candidates[1][0].pixel.x(), c);  // views in camera order
  }
}

TEST(FrameAssembler, IncompleteFrameWaitsUntilItsDeadlineThenGoesWithoutTheMissingView) {
  FrameAssembler a(Options(3), Body25Layout());
  const auto t0 = Clock::now();
  a.Add(0, 0, Sample(), t0);
  a.Add(1, 0, Sample(), t0 + milliseconds(5));
  EXPECT_TRUE(a.Poll(t0 + milliseconds(39)).empty());
  ASSERT_TRUE(a.NextDeadline().has_value());
  EXPECT_EQ(*a.NextDeadline(), t0 + milliseconds(40));
  const auto frames = a.Poll(t0 + milliseconds(40));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(frames[0].complete);
  EXPECT_FALSE(frames[0].present[2]);
  EXPECT_EQ(frames[0].views[2].candidates.size(), 25u);  // an empty view, shaped for the layout
  EXPECT_EQ(a.delivery()[2].missing, 1);
  // The straggler is late now: rejected and counted, never crashes the frame.
  EXPECT_EQ(a.Add(2, 0, Sample(), t0 + milliseconds(50)), SampleVerdict::kLate);
  EXPECT_EQ(a.delivery()[2].late, 1);
}

TEST(FrameAssembler, FramesComeOutInOrderEvenWhenALaterOneCompletesFirst) {
  FrameAssembler a(Options(2), Body25Layout());
  const auto t0 = Clock::now();
  a.Add(0, 0, Sample(), t0);
  a.Add(0, 1, Sample(), t0 + milliseconds(1));
  a.Add(1, 1, Sample(), t0 + milliseconds(2));  // frame 1 complete, frame 0 not
  EXPECT_TRUE(a.Poll(t0 + milliseconds(3)).empty());
  a.Add(1, 0, Sample(), t0 + milliseconds(4));
  const auto frames = a.Poll(t0 + milliseconds(4));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame_id, 0);
  EXPECT_EQ(frames[1].frame_id, 1);
}

TEST(FrameAssembler, DeadCameraLeavesTheExpectedSetAndRejoinsWhenBack) {
  FrameAssembler a(Options(2), Body25Layout());
  auto t = Clock::now();
  for (int f = 0; f < 3; ++f, t += milliseconds(100)) {  // camera 1 silent for 3 frames
    a.Add(0, f, Sample(), t);
    ASSERT_EQ(a.Poll(t + milliseconds(40)).size(), 1u);
  }
  EXPECT_FALSE(a.delivery()[1].expected);
  a.Add(0, 3, Sample(), t);  // without camera 1 expected, frame 3 is complete at once
  auto frames = a.Poll(t);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].complete);
  t += milliseconds(100);
  EXPECT_EQ(a.Add(1, 4, Sample(), t), SampleVerdict::kAccepted);  // back
  EXPECT_TRUE(a.delivery()[1].expected);
  a.Add(0, 4, Sample(), t);
  frames = a.Poll(t);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].present[1]);
  EXPECT_EQ(a.delivery()[1].missing, 4);
  EXPECT_EQ(a.delivery()[1].received, 1);
}

TEST(FrameAssembler, RejectsDuplicatesBadCamerasAndMalformedSamples) {
  FrameAssembler a(Options(2), Body25Layout());
  const auto t0 = Clock::now();
  EXPECT_EQ(a.Add(0, 0, Sample(), t0), SampleVerdict::kAccepted);
  EXPECT_EQ(a.Add(0, 0, Sample(), t0), SampleVerdict::kDuplicate);
  EXPECT_EQ(a.Add(5, 0, Sample(), t0), SampleVerdict::kBadCamera);
  EXPECT_EQ(a.Add(-1, 0, Sample(), t0), SampleVerdict::kBadCamera);
  ViewDetections wrong_shape = Sample();
  wrong_shape.pafs[0] = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_EQ(a.Add(1, 0, wrong_shape, t0), SampleVerdict::kMalformed);
  ViewDetections nan = Sample(std::nan(""));
  EXPECT_EQ(a.Add(1, 0, nan, t0), SampleVerdict::kMalformed);
  EXPECT_EQ(a.delivery()[0].rejected, 1);
  EXPECT_EQ(a.delivery()[1].rejected, 2);
}

TEST(FrameAssembler, TooManyWaitingFramesForceTheOldestOut) {
  FrameAssemblerOptions o = Options(2);
  o.max_pending_frames = 2;
  FrameAssembler a(o, Body25Layout());
  const auto t0 = Clock::now();
  for (int f = 0; f < 3; ++f) a.Add(0, f, Sample(), t0);
  const auto frames = a.Poll(t0);  // no deadline passed, but 3 > 2 frames wait
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].frame_id, 0);
  EXPECT_EQ(a.pending_frames(), 2);
  EXPECT_EQ(a.Flush().size(), 2u);
  EXPECT_EQ(a.last_assembled(), 2);
}

// Recorded sources: a slow view is waited for far past the live deadline; only a camera
// silent for stall_ms is dropped, and it rejoins with its next sample.
TEST(FrameAssembler, CompleteFramesWaitForSlowViewsAndDropOnlyASilentCamera) {
  FrameAssemblerOptions o = Options(2);
  o.complete_frames = true;
  o.stall_ms = 1000;
  FrameAssembler a(o, Body25Layout());
  const auto t0 = Clock::now();
  a.Add(0, 0, Sample(), t0);
  EXPECT_TRUE(a.Poll(t0 + milliseconds(900)).empty());  // 22 x the live deadline: still waiting
  a.Add(1, 0, Sample(), t0 + milliseconds(950));
  auto frames = a.Poll(t0 + milliseconds(950));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].complete);
  // Camera 1 heard last at 950 ms: frame 1 waits for it until 1950 ms, then goes without.
  a.Add(0, 1, Sample(), t0 + milliseconds(1000));
  ASSERT_TRUE(a.NextDeadline().has_value());
  EXPECT_EQ(*a.NextDeadline(), t0 + milliseconds(1950));
  EXPECT_TRUE(a.Poll(t0 + milliseconds(1949)).empty());
  frames = a.Poll(t0 + milliseconds(1950));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(frames[0].present[1]);
  EXPECT_EQ(a.delivery()[1].stalls, 1);
  EXPECT_FALSE(a.delivery()[1].expected);
  // Dropped, it holds nothing back; back, frames wait for it again.
  a.Add(0, 2, Sample(), t0 + milliseconds(2000));
  EXPECT_EQ(a.Poll(t0 + milliseconds(2000)).size(), 1u);
  a.Add(1, 3, Sample(), t0 + milliseconds(2100));
  EXPECT_TRUE(a.delivery()[1].expected);
  EXPECT_TRUE(a.Poll(t0 + milliseconds(2100)).empty());  // frame 3 waits for camera 0 now
}

// A corrupt or forged frame id (issue 18: 2147483647 stopped fusion at 123 of 200 frames).
TEST(FrameAssembler, AFrameIdFarAheadMidRunIsRefusedAndCountedAndFramesGoOn) {
  FrameAssembler a(Options(3), Body25Layout());
  const auto t0 = Clock::now();
  for (int c = 0; c < 3; ++c) a.Add(c, 0, Sample(), t0);
  ASSERT_EQ(a.Poll(t0).size(), 1u);
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(a.Add(1, 2147483647, Sample(), t0), SampleVerdict::kOutOfWindow);  // durability delivers it again
  EXPECT_EQ(a.delivery()[1].out_of_window, 20);
  EXPECT_EQ(a.pending_frames(), 0);
  EXPECT_FALSE(a.InWindow(2147483647));
  EXPECT_TRUE(a.InWindow(1));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a.Add(c, 1, Sample(), t0), SampleVerdict::kAccepted);
  const auto frames = a.Poll(t0);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].frame_id, 1);
  EXPECT_EQ(a.last_assembled(), 1);
  EXPECT_EQ(a.clock_jumps(), 0);
}

TEST(FrameAssembler, AFarFrameTakenBeforeTheRigsFrameWasKnownIsDiscardedNotAssembled) {
  FrameAssemblerOptions o = Options(2);
  o.complete_frames = true;
  FrameAssembler a(o, Body25Layout());
  const auto t0 = Clock::now();
  EXPECT_EQ(a.Add(0, 2000000000, Sample(), t0), SampleVerdict::kAccepted);  // first: nothing to judge it by
  for (int f = 0; f < 3; ++f)
    for (int c = 0; c < 2; ++c) a.Add(c, f, Sample(), t0);
  const auto frames = a.Poll(t0);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames.back().frame_id, 2);
  EXPECT_EQ(a.pending_frames(), 0);  // the far frame went at once, without waiting for camera 1
  EXPECT_EQ(a.delivery()[0].out_of_window, 1);
  EXPECT_TRUE(a.Flush().empty());
}

TEST(FrameAssembler, AssemblyFollowsTheRigWhenMostCamerasAgreeItsClockJumped) {
  FrameAssemblerOptions o = Options(3);
  o.frame_ids.max_frames_away = 100;
  o.frame_ids.jump_after = 2;
  FrameAssembler a(o, Body25Layout());
  const auto t0 = Clock::now();
  // A forged first sample went out alone at its deadline: the real frames are far behind it.
  a.Add(2, 1000000, Sample(), t0);
  ASSERT_EQ(a.Poll(t0 + milliseconds(40)).size(), 1u);
  EXPECT_EQ(a.last_assembled(), 1000000);
  const auto t1 = t0 + milliseconds(50);
  EXPECT_EQ(a.Add(0, 0, Sample(), t1), SampleVerdict::kOutOfWindow);
  EXPECT_EQ(a.Add(1, 0, Sample(), t1), SampleVerdict::kOutOfWindow);
  EXPECT_EQ(a.Add(0, 1, Sample(), t1), SampleVerdict::kOutOfWindow);
  EXPECT_EQ(a.Add(1, 1, Sample(), t1), SampleVerdict::kAccepted);  // cameras 0 and 1 agree: 2 of 3
  EXPECT_EQ(a.clock_jumps(), 1);
  EXPECT_EQ(a.last_assembled(), 0);  // frames from 1 (the lowest agreeing id) on are taken
  EXPECT_EQ(a.Add(0, 1, Sample(), t1), SampleVerdict::kAccepted);
  EXPECT_EQ(a.Add(2, 1, Sample(), t1), SampleVerdict::kAccepted);
  const auto frames = a.Poll(t1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].frame_id, 1);
  EXPECT_TRUE(frames[0].complete);
}

TEST(FrameAssembler, AfterAStallTheFramesWaitingAreHandedOutAndTheNewOnesTaken) {
  FrameAssemblerOptions o = Options(2);
  o.frame_ids.max_frames_away = 100;
  o.frame_ids.jump_after = 1;
  FrameAssembler a(o, Body25Layout());
  const auto t0 = Clock::now();
  for (int c = 0; c < 2; ++c) a.Add(c, 0, Sample(), t0);
  ASSERT_EQ(a.Poll(t0).size(), 1u);
  a.Add(0, 1, Sample(), t0);  // frame 1 waits for camera 1 when fusion stalls
  EXPECT_EQ(a.Add(0, 500, Sample(), t0), SampleVerdict::kOutOfWindow);
  EXPECT_EQ(a.Add(1, 500, Sample(), t0), SampleVerdict::kAccepted);
  EXPECT_EQ(a.Add(0, 500, Sample(), t0), SampleVerdict::kAccepted);
  const auto frames = a.Poll(t0);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].frame_id, 1);
  EXPECT_FALSE(frames[0].complete);
  EXPECT_EQ(frames[1].frame_id, 500);
  EXPECT_TRUE(frames[1].complete);
}

TEST(FrameAssembler, OptionsAreValidated) {
  FrameAssemblerOptions o;
  EXPECT_THROW(FrameAssembler(o, Body25Layout()), std::invalid_argument);
  o = Options(2);
  o.deadline_ms = -1;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = Options(2);
  o.stall_ms = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = Options(2);
  o.frame_ids.jump_after = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
