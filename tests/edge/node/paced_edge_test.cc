// A paced edge (recorded input under flow control) against a stand-in fusion node over DDS:
// frames go out as the acknowledgements (skeletons) come back, and an edge that starts
// while fusion is mid-run skips the frames fusion already assembled.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <thread>
#include <vector>

#include "common/dds/config.h"
#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "edge/node/edge_node.h"
#include "tests/support/front_camera.h"

namespace tcap {
namespace {

TEST(PacedEdge, StartsAfterTheFramesFusionAssembledAndAdvancesOnItsAcknowledgements) {
  dds::ParticipantOptions po;
  po.domain_id = 175 + getpid() % 5;  // 175..179: next to health-only traffic (monitor tests)
  po.config = dds::LoopbackConfigXml();
  std::atomic<bool> stop{false}, done{false};
  std::vector<int64_t> received;
  // The stand-in fusion: says it assembled frames up to 41 and acknowledges every frame.
  std::thread fusion([&] {
    dds::Participant participant(po);
    dds::Topic<tcap_BodyDetections> detections_topic(participant);
    dds::Topic<tcap_Skeletons> skeletons_topic(participant);
    dds::Topic<tcap_NodeHealth> health_topic(participant);
    dds::Reader<tcap_BodyDetections> detections(participant, detections_topic,
                                                dds::CameraQos<tcap_BodyDetections>(testing::FrontCamera().name()));
    dds::Writer<tcap_Skeletons> skeletons(participant, skeletons_topic);
    dds::Writer<tcap_NodeHealth> health(participant, health_topic);
    dds::HealthReport report;
    report.node_id = "fusion";
    report.role = "fusion";
    report.frames = 42;
    report.last_frame_id = 41;
    while (!done) {
      health.WriteStamped(*dds::ToWire(report));
      detections.Take([&](const tcap_BodyDetections& sample, const dds_sample_info_t&) {
        const int64_t frame = static_cast<int64_t>(dds::FromWire(sample).header.frame_id);
        received.push_back(frame);
        dds::SkeletonsMessage ack;
        ack.header.frame_id = static_cast<uint64_t>(frame);
        ack.header.node_id = "fusion";
        skeletons.WriteStamped(*dds::ToWire(ack));
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  EdgeNodeOptions options;
  options.dds = po;
  options.paced = true;
  options.ack_timeout_s = 5;
  options.linger_s = 1;
  std::vector<ViewDetections> frames(50, ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count()));
  EdgeNode edge(options, testing::FrontCamera(), std::move(frames));
  const EdgeRunSummary s = edge.Run(stop);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  done = true;
  fusion.join();
  EXPECT_EQ(s.frames_skipped, 42);
  EXPECT_EQ(s.published, 8);  // frames 42..49
  EXPECT_EQ(s.ack_timeouts, 0);
  ASSERT_EQ(received.size(), 8u);
  for (size_t i = 0; i < received.size(); ++i) EXPECT_EQ(received[i], 42 + static_cast<int64_t>(i));
}

}  // namespace
}  // namespace tcap
