// Fusion's frame accounting: frame ids never assembled are lost for every camera, frames
// assembled without a camera (the assembler's count) are lost for that camera; the health
// report carries both.
#include "fusion/node/frame_accounting.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "common/dds/config.h"
#include "common/dds/topics.h"
#include "fusion/node/fusion_node.h"
#include "synthetic/world.h"
#include "tests/support/front_camera.h"

namespace tcap {
namespace {

/// A camera's delivery counts with `missing` frames assembled without its view.
CameraDelivery Missing(int64_t missing) {
  CameraDelivery d;
  d.missing = missing;
  return d;
}

TEST(FrameAccounting, GapsHeadAndTailOfAKnownRunAreLost) {
  FrameAccounting a(10);  // frames 0..9
  a.Assembled(2);         // 0, 1 never came
  a.Assembled(3);         // without camera 1
  a.Assembled(6);         // 4, 5 never came; without camera 0
  a.Finish();             // 7, 8, 9 never came
  EXPECT_EQ(a.frames_lost(), 7);
  EXPECT_EQ(a.CameraLost(Missing(1)), 7 + 1);
  EXPECT_EQ(a.CameraLost(Missing(1)), 7 + 1);
  a.Finish();
  EXPECT_EQ(a.frames_lost(), 7) << "the tail is counted once";
}

TEST(FrameAccounting, AnUnknownRunStartsAtItsFirstFrame) {
  FrameAccounting a(-1);
  a.Assembled(40);
  a.Assembled(41);
  a.Assembled(45);  // without the camera
  a.Finish();
  EXPECT_EQ(a.frames_lost(), 3);
  EXPECT_EQ(a.CameraLost(Missing(1)), 4);
}

TEST(FrameAccounting, ARunThatAssembledNothingLostEveryFrame) {
  FrameAccounting a(150);
  a.Finish();
  EXPECT_EQ(a.frames_lost(), 150);
  EXPECT_EQ(a.CameraLost(Missing(0)), 150);
}

TEST(FrameAccounting, TheHealthReportCarriesTheLostFramesPerCamera) {
  FrameAccounting a(5);
  a.Assembled(1);  // without the camera
  a.Finish();
  dds::HealthReport report;
  AddFrameAccounting(a, {testing::FrontCamera()}, {Missing(1)}, &report);
  EXPECT_EQ(report.frames_lost, 4u);
  ASSERT_EQ(report.counters.size(), 1u);
  EXPECT_EQ(report.counters[0].first, "lost_front");
  EXPECT_EQ(report.counters[0].second, 5u);
}

// Over DDS: frames the edges skipped (4 and 5 from everyone, 8 from camera 1) are in the
// node's summary, per camera too.
TEST(FrameAccountingDds, TheFusionSummaryCountsFramesNoCameraSentAndPerCamera) {
  SyntheticWorldOptions wo;
  wo.camera_count = 2;
  wo.person_count = 1;
  wo.frame_count = 12;
  const SyntheticWorld world(wo);
  FusionNodeOptions options;
  options.expected_frames = 12;
  options.idle_timeout_s = 3;
  options.assembly.deadline_ms = 50;
  options.dds.domain_id = 205 + getpid() % 5;  // 205..209
  options.dds.config = dds::LoopbackConfigXml();
  FusionNode node(options, world.cameras());
  const std::atomic<bool> stop{false};
  FusionRunSummary summary;
  std::thread fusion([&] { summary = node.Run(stop); });
  dds::Participant participant(options.dds);
  dds::Topic<tcap_BodyDetections> topic(participant);
  std::vector<dds::Writer<tcap_BodyDetections>> writers;  // one per camera, in its partition
  for (const Camera& camera : world.cameras())
    writers.emplace_back(participant, topic, dds::CameraQos<tcap_BodyDetections>(camera.name()));
  for (const auto& writer : writers) ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(10)));
  for (int f = 0; f < 12; ++f) {
    for (int camera = 0; camera < 2; ++camera) {
      if (f == 4 || f == 5 || (f == 8 && camera == 1)) continue;
      dds::DetectionsMessage m;
      m.header.camera_id = camera;
      m.header.frame_id = static_cast<uint64_t>(f);
      m.header.node_id = "test";
      m.view = world.Frame(f).detections[camera];
      writers[static_cast<size_t>(camera)].WriteStamped(*dds::ToWire(m));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  fusion.join();
  EXPECT_EQ(summary.frames, 10);
  EXPECT_EQ(summary.frames_lost, 2);
  EXPECT_EQ(summary.cameras_lost, (std::vector<int64_t>{2, 3}));
}

}  // namespace
}  // namespace tcap
