// An edge on the live schedule (not paced) that cannot keep up sheds load by skipping to the
// newest due frame, and counts every frame it did not publish: published + lost == offered.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "common/dds/config.h"
#include "common/dds/convert.h"
#include "edge/node/edge_node.h"
#include "tests/support/front_camera.h"

namespace tcap {
namespace {

constexpr int kFrames = 30;
constexpr double kFps = 50;  // a 20 ms period

/// Empty detections; some frames take `stall_ms` to detect (an overloaded edge). Records
/// which frames the node asked for.
class StallingSource : public DetectionSource {
 public:
  StallingSource(std::vector<int> stalls, double stall_ms, std::vector<int>* asked)
      : stalls_(std::move(stalls)), stall_ms_(stall_ms), asked_(asked) {}
  std::optional<ViewDetections> Detect(int frame) override {
    asked_->push_back(frame);
    if (std::find(stalls_.begin(), stalls_.end(), frame) != stalls_.end())
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(stall_ms_));
    return ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count());
  }
  std::optional<int> FrameCount() const override { return kFrames; }
  const SkeletonLayout& layout() const override { return Body25Layout(); }

 private:
  std::vector<int> stalls_;
  double stall_ms_;
  std::vector<int>* asked_;
};

EdgeNodeOptions LiveOptions() {
  EdgeNodeOptions options;
  options.dds.domain_id = 200 + getpid() % 5;  // 200..204
  options.dds.config = dds::LoopbackConfigXml();
  options.fps = kFps;
  options.wait_for_fusion_s = 0;  // nobody listens: the schedule is what is tested
  options.linger_s = 0;
  options.max_lag_ms = 0;  // shed at once: always the newest due frame
  return options;
}

void ExpectEveryFrameAccountedFor(const EdgeRunSummary& s) {
  EXPECT_EQ(s.frames_offered, kFrames);
  EXPECT_EQ(s.published + s.frames_lost, s.frames_offered);
  EXPECT_EQ(s.frames_lost, s.frames_behind + s.frames_late_start + s.frames_skipped + s.dropped +
                               s.frames_failed + s.frames_wrong_size);
}

TEST(OverloadedEdge, SkipsToTheNewestDueFrameAndCountsEverySkippedFrame) {
  std::vector<int> asked;
  // 70 ms on frames 5 and 15: frame 5 ends at >= 170 ms, when frame 8 is due, so frames 6
  // and 7 at least are skipped; the same after frame 15.
  EdgeNode edge(LiveOptions(), testing::FrontCamera(), std::make_unique<StallingSource>(std::vector<int>{5, 15}, 70, &asked),
                nullptr);
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  ExpectEveryFrameAccountedFor(s);
  EXPECT_GE(s.frames_behind, 4);
  EXPECT_EQ(s.frames_late_start, 0);
  EXPECT_EQ(s.published, static_cast<int64_t>(asked.size()));
  EXPECT_EQ(asked.back(), kFrames - 1) << "the last frame is always due, so always read";
  for (const int skipped : {6, 7, 16, 17}) EXPECT_EQ(std::count(asked.begin(), asked.end(), skipped), 0) << skipped;
  for (size_t i = 1; i < asked.size(); ++i) EXPECT_GT(asked[i], asked[i - 1]);
}

TEST(OverloadedEdge, AStartPastTheRigScheduleCountsTheFramesAlreadyDue) {
  std::vector<int> asked;
  EdgeNodeOptions options = LiveOptions();
  // Frame 0 was due 210 ms ago: frames 0..10 are gone (10.5 periods, rounded up).
  options.start_wall_ns = dds::WallClockNs() - 210'000'000;
  EdgeNode edge(options, testing::FrontCamera(), std::make_unique<StallingSource>(std::vector<int>{}, 0, &asked), nullptr);
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  ExpectEveryFrameAccountedFor(s);
  // At least 11; more when the node itself takes a while to start (a loaded machine).
  EXPECT_GE(s.frames_late_start, 11);
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked.front(), s.frames_late_start) << "the first frame read is the first not already gone";
}

TEST(OverloadedEdge, AStartPastTheLastFrameLosesEveryFrameAndNoMore) {
  std::vector<int> asked;
  EdgeNodeOptions options = LiveOptions();
  options.start_wall_ns = dds::WallClockNs() - 2'000'000'000;  // 100 periods ago, 30 frames
  EdgeNode edge(options, testing::FrontCamera(), std::make_unique<StallingSource>(std::vector<int>{}, 0, &asked), nullptr);
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  ExpectEveryFrameAccountedFor(s);
  EXPECT_EQ(s.frames_late_start, kFrames);
  EXPECT_EQ(s.published, 0);
  EXPECT_TRUE(asked.empty());
}

TEST(OverloadedEdge, ALagWithinMaxLagIsPublishedLateNotSkipped) {
  std::vector<int> asked;
  EdgeNodeOptions options = LiveOptions();
  options.max_lag_ms = 1000;  // a 70 ms stall is absorbed
  EdgeNode edge(options, testing::FrontCamera(), std::make_unique<StallingSource>(std::vector<int>{5}, 70, &asked),
                nullptr);
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  ExpectEveryFrameAccountedFor(s);
  EXPECT_EQ(s.frames_lost, 0);
  EXPECT_EQ(s.published, kFrames);
}

TEST(OverloadedEdge, AnEdgeThatKeepsUpLosesNothing) {
  std::vector<int> asked;
  EdgeNodeOptions options = LiveOptions();
  options.fps = 10;  // 100 ms a frame: time enough on a loaded machine
  EdgeNode edge(options, testing::FrontCamera(), std::make_unique<StallingSource>(std::vector<int>{}, 0, &asked), nullptr);
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  ExpectEveryFrameAccountedFor(s);
  EXPECT_EQ(s.frames_lost, 0);
  EXPECT_EQ(s.published, kFrames);
}

}  // namespace
}  // namespace tcap
