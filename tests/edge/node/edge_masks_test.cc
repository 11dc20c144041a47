// An edge reads the visibility masks of its own camera's partition only (common/dds/topics.h),
// and a mask there that claims another camera is counted as malformed, never used.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <thread>
#include <vector>

#include "common/dds/config.h"
#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "common/dds/sequence.h"
#include "edge/node/edge_node.h"
#include "tests/support/front_camera.h"

namespace tcap {
namespace {

dds::Owned<tcap_VisibilityMask> Mask(int camera, uint64_t frame) {
  dds::Owned<tcap_VisibilityMask> m;
  dds::ToWire(dds::Header{camera, frame, 0, 0, "fusion"}, &m->header);
  m->width = 8, m->height = 8;
  dds::AllocSequence(&m->labels, 64);
  return m;
}

TEST(EdgeMasks, OnlyItsOwnCamerasPartitionReachesItAndAForeignCameraThereIsMalformed) {
  dds::ParticipantOptions po;
  po.domain_id = 80 + getpid() % 10;  // 80..89: otherwise only the DDS tests, on topics of their own
  po.config = dds::LoopbackConfigXml();
  const Camera camera = testing::FrontCamera();
  std::atomic<bool> done{false};
  // The stand-in fusion: in the edge's partition, masks claiming camera 1 (the edge is
  // camera 0); in another camera's partition, masks claiming camera 0.
  std::thread fusion([&] {
    dds::Participant participant(po);
    dds::Topic<tcap_BodyDetections> detections_topic(participant);
    dds::Topic<tcap_VisibilityMask> masks_topic(participant);
    dds::Reader<tcap_BodyDetections> detections(participant, detections_topic,
                                                dds::CameraQos<tcap_BodyDetections>(camera.name()));
    dds::Writer<tcap_VisibilityMask> own(participant, masks_topic, dds::CameraQos<tcap_VisibilityMask>(camera.name()));
    dds::Writer<tcap_VisibilityMask> other(participant, masks_topic, dds::CameraQos<tcap_VisibilityMask>("other"));
    for (uint64_t frame = 0; !done; ++frame) {
      own.Write(*Mask(1, frame % 20));
      other.Write(*Mask(0, frame % 20));
      detections.Take([](const tcap_BodyDetections&, const dds_sample_info_t&) {});
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  EdgeNodeOptions options;
  options.dds = po;
  options.fps = 25;
  options.linger_s = 0.5;
  const ViewDetections empty = ViewDetections::Empty(Body25Layout().joint_count(), Body25Layout().limb_count());
  std::vector<ViewDetections> frames(25, empty);
  EdgeNode edge(options, camera, std::move(frames));
  const std::atomic<bool> stop{false};
  const EdgeRunSummary s = edge.Run(stop);
  done = true;
  fusion.join();
  EXPECT_EQ(s.published, 25);
  EXPECT_GE(s.malformed_masks, 1);  // its own partition's, claiming camera 1
  EXPECT_EQ(s.masks_received, 0);   // the other partition's never arrive
}

}  // namespace
}  // namespace tcap
