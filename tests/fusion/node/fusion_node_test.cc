// The fusion node over DDS (loopback, a domain of this test alone): malformed, out-of-range
// and out-of-order samples are rejected and counted, the good ones still make frames.
#include "fusion/node/fusion_node.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <thread>

#include "common/dds/config.h"
#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "common/parts/part_observation.h"
#include "synthetic/world.h"

namespace tcap {
namespace {

/// One person seen by `cameras` cameras for `frames` frames.
SyntheticWorld OnePerson(int cameras, int frames) {
  SyntheticWorldOptions wo;
  wo.camera_count = cameras;
  wo.person_count = 1;
  wo.frame_count = frames;
  return SyntheticWorld(wo);
}

/// A node for `frames` frames on a loopback domain of this test alone (`base` + pid).
FusionNodeOptions TestNode(int frames, int base, double deadline_ms) {
  FusionNodeOptions options;
  options.expected_frames = frames;
  options.idle_timeout_s = 3;
  options.assembly.deadline_ms = deadline_ms;
  options.dds.domain_id = base + getpid() % 20;
  options.dds.config = dds::LoopbackConfigXml();
  return options;
}

/// A fusion node run on a thread of its own, fed by test writers of detections and part
/// observations on its domain, one per camera in that camera's partition (a participant
/// that other test readers may join).
class NodeUnderTest {
 public:
  NodeUnderTest(const FusionNodeOptions& options, const std::vector<Camera>& cameras)
      : node_(options, cameras), participant_(options.dds), topic_(participant_), parts_topic_(participant_) {
    writers_.reserve(cameras.size());
    parts_writers_.reserve(cameras.size());
    for (const Camera& camera : cameras) {
      writers_.emplace_back(participant_, topic_, dds::CameraQos<tcap_BodyDetections>(camera.name()));
      parts_writers_.emplace_back(participant_, parts_topic_, dds::CameraQos<tcap_PartObservations>(camera.name()));
    }
  }
  ~NodeUnderTest() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  /// Starts the run; true once the node's readers matched every test writer.
  bool Start() {
    thread_ = std::thread([this] { summary_ = node_.Run(stop_); });
    for (const auto& writer : writers_)
      if (!writer.WaitForReaders(1, std::chrono::seconds(10))) return false;
    for (const auto& writer : parts_writers_)
      if (!writer.WaitForReaders(1, std::chrono::seconds(10))) return false;
    return true;
  }
  /// Publishes `view` as camera `camera`'s frame `frame` in camera `through`'s partition
  /// (`camera`'s own when negative); `tamper` may change the wire sample.
  void Send(int camera, uint64_t frame, const ViewDetections& view,
            const std::function<void(tcap_BodyDetections&)>& tamper = {}, int through = -1) {
    dds::DetectionsMessage m;
    m.header.camera_id = camera;
    m.header.frame_id = frame;
    m.header.node_id = "test";
    m.view = view;
    auto wire = dds::ToWire(m);
    if (tamper) tamper(*wire);
    writers_.at(static_cast<size_t>(through < 0 ? camera : through)).WriteStamped(*wire);
  }
  /// Publishes one face observation as camera `camera`'s parts of frame `frame`, in camera
  /// `through`'s partition (`camera`'s own when negative).
  void SendParts(int camera, uint64_t frame, int through = -1) {
    dds::PartObservationsMessage m;
    m.header.camera_id = camera;
    m.header.frame_id = frame;
    m.header.node_id = "test";
    PartObservation face;
    face.view = camera;
    face.person_id = 0;
    face.part = BodyPart::kFace;
    face.box = {100, 100, 40, 40};
    face.keypoints = Eigen::Matrix3Xd::Constant(3, BodyPartKeypointCount(BodyPart::kFace), 0.5);
    m.parts = {face};
    parts_writers_.at(static_cast<size_t>(through < 0 ? camera : through)).WriteStamped(*dds::ToWire(m));
  }
  /// Sends frames 0 .. frames - 1 with `send(f)`, `period` apart (a live rig's pace), and
  /// waits for the end of the run (its expected frames, or the idle timeout).
  FusionRunSummary Play(int frames, const std::function<void(int)>& send,
                        std::chrono::milliseconds period = std::chrono::milliseconds(60)) {
    for (int f = 0; f < frames; ++f) {
      send(f);
      std::this_thread::sleep_for(period);
    }
    thread_.join();
    return summary_;
  }
  dds::Participant& participant() { return participant_; }

 private:
  FusionNode node_;
  std::atomic<bool> stop_{false};
  FusionRunSummary summary_;
  std::thread thread_;
  dds::Participant participant_;
  dds::Topic<tcap_BodyDetections> topic_;
  std::vector<dds::Writer<tcap_BodyDetections>> writers_;  ///< by camera
  dds::Topic<tcap_PartObservations> parts_topic_;
  std::vector<dds::Writer<tcap_PartObservations>> parts_writers_;  ///< by camera
};

TEST(FusionNodeDds, RejectsAndCountsBadSamplesAndKeepsGoing) {
  const SyntheticWorld world = OnePerson(2, 12);
  NodeUnderTest rig(TestNode(12, 160, 50), world.cameras());
  ASSERT_TRUE(rig.Start());
  auto send = [&](int camera, int frame, bool break_paf) {
    rig.Send(
        camera, static_cast<uint64_t>(frame), world.Frame(frame).detections[std::max(0, std::min(camera, 1))],
        [&](tcap_BodyDetections& wire) {
          if (break_paf) wire.pafs._buffer[0].rows += 3;  // sizes no longer match the candidates
        },
        std::min(camera, 1));
  };
  const FusionRunSummary summary = rig.Play(12, [&](int f) {
    send(0, f, false);
    send(1, f, false);
    if (f == 3) send(0, 4, true);   // malformed
    if (f == 5) send(7, 5, false);  // a camera the rig does not have (in camera 1's partition)
    if (f == 8) send(1, 2, false);  // long done: out of order
  });
  EXPECT_EQ(summary.frames, 12);
  EXPECT_EQ(summary.malformed, 2);
  ASSERT_EQ(summary.cameras.size(), 2u);
  EXPECT_EQ(summary.cameras[1].late, 1);
  EXPECT_EQ(summary.cameras[0].received, 12);
  EXPECT_EQ(summary.cameras[1].received, 12);
}

// Issue 18: one forged sample with frame id 2147483647 stopped fusion at 123 of 200 frames,
// and 2^31 made it exit on every restart. Far ids are refused and counted, every time
// durability delivers them again, and the real frames all come out.
TEST(FusionNodeDds, ForgedFrameIdsAreRefusedAndCountedAndEveryRealFrameComesOut) {
  const SyntheticWorld world = OnePerson(2, 12);
  FusionNodeOptions options = TestNode(12, 140, 50);
  const std::string folder = ::testing::TempDir() + "/forged_ids_" + std::to_string(getpid());
  options.out = folder;
  NodeUnderTest rig(options, world.cameras());
  ASSERT_TRUE(rig.Start());
  auto send = [&](int camera, uint64_t frame, int source_frame) {
    rig.Send(camera, frame, world.Frame(source_frame).detections[camera]);
  };
  const FusionRunSummary summary = rig.Play(12, [&](int f) {
    send(0, static_cast<uint64_t>(f), f);
    send(1, static_cast<uint64_t>(f), f);
    if (f >= 3 && f <= 5) send(1, 2147483647u, f);  // far ahead: out of the window
    if (f == 6) send(0, uint64_t{1} << 31, f);        // beyond any frame id: malformed
    if (f == 7) send(0, uint64_t{1} << 32, f);        // was written as frame 0
  });
  EXPECT_EQ(summary.frames, 12);
  EXPECT_EQ(summary.malformed, 2);
  EXPECT_EQ(summary.out_of_window, 3);
  EXPECT_EQ(summary.clock_jumps, 0);
  ASSERT_EQ(summary.cameras.size(), 2u);
  EXPECT_EQ(summary.cameras[1].out_of_window, 3);
  EXPECT_EQ(summary.cameras[0].received, 12);
  EXPECT_EQ(summary.cameras[1].received, 12);
  EXPECT_TRUE(std::filesystem::exists(folder + "/keypoints3d/000011.json"));
  EXPECT_FALSE(std::filesystem::exists(folder + "/keypoints3d/2147483647.json"));
  std::filesystem::remove_all(folder);
}

// Issue 18: an edge claiming another camera's views. Camera 1 never sends frames 4 to 6;
// samples claiming them come through camera 0's partition. Fusion refuses and counts each,
// assembles none of them (camera 1's views of 4..6 stay missing), and every real frame
// comes out. Security off: the check is fusion's own.
TEST(FusionNodeDds, ASampleClaimingAnotherCameraThanItsPartitionsIsRefused) {
  const SyntheticWorld world = OnePerson(2, 12);
  NodeUnderTest rig(TestNode(12, 60, 50), world.cameras());  // 60..79
  ASSERT_TRUE(rig.Start());
  const FusionRunSummary summary = rig.Play(12, [&](int f) {
    const FrameDetections views = world.Frame(f).detections;
    rig.Send(0, static_cast<uint64_t>(f), views[0]);
    if (f >= 4 && f <= 6)
      rig.Send(1, static_cast<uint64_t>(f), views[1], {}, 0);  // forged: camera 1 through camera 0
    else
      rig.Send(1, static_cast<uint64_t>(f), views[1]);
  });
  EXPECT_EQ(summary.frames, 12);
  EXPECT_EQ(summary.malformed, 3);
  ASSERT_EQ(summary.cameras.size(), 2u);
  EXPECT_EQ(summary.cameras[0].received, 12);
  EXPECT_EQ(summary.cameras[1].received, 9);
  EXPECT_EQ(summary.cameras[1].missing, 3);
  EXPECT_EQ(summary.views_missing, 3);
}

// The same for part observations: parts claiming camera 1 that come through camera 0's
// partition are refused and counted, camera 1's own are taken.
TEST(FusionNodeDds, PartsClaimingAnotherCameraThanTheirPartitionsAreRefused) {
  const SyntheticWorld world = OnePerson(2, 8);
  NodeUnderTest rig(TestNode(8, 100, 50), world.cameras());  // 100..119
  ASSERT_TRUE(rig.Start());
  // Each frame's parts go out before its detections, so that they are in the node's reader
  // before the frame (the last one included) completes, however loaded the machine.
  const FusionRunSummary summary = rig.Play(8, [&](int f) {
    const FrameDetections views = world.Frame(f).detections;
    rig.SendParts(1, static_cast<uint64_t>(f), f % 2 == 0 ? 0 : -1);  // even frames forged
    rig.Send(0, static_cast<uint64_t>(f), views[0]);
    rig.Send(1, static_cast<uint64_t>(f), views[1]);
  });
  EXPECT_EQ(summary.frames, 8);
  EXPECT_EQ(summary.parts_malformed, 4);
  EXPECT_EQ(summary.part_samples, 4);
  EXPECT_EQ(summary.parts_received, 4);
  EXPECT_EQ(summary.malformed, 0);
}

// Live: a camera whose views always miss the deadline is counted, view by view, in the
// summary, and the warning window says so while it happens.
TEST(FusionNodeDds, MostViewsLateIsCountedAndWarned) {
  const SyntheticWorld world = OnePerson(3, 10);
  FusionNodeOptions options = TestNode(10, 180, 20);
  options.late_window_s = 0.2;
  NodeUnderTest rig(options, world.cameras());
  ASSERT_TRUE(rig.Start());
  // Only camera 0 ever delivers: two views of three are missing.
  const FusionRunSummary summary =
      rig.Play(10, [&](int f) { rig.Send(0, static_cast<uint64_t>(f), world.Frame(f).detections[0]); });
  EXPECT_EQ(summary.frames, 10);
  EXPECT_EQ(summary.views_expected, 30);
  EXPECT_EQ(summary.views_missing, 20);
  EXPECT_GE(summary.late_warnings, 1);
  EXPECT_EQ(summary.frames_with_people, 0);  // one view triangulates nobody
}

// Live calibration check: camera 2 turns 2 degrees at frame 40 (its detections move by
// K R K^-1, its calibration stays); the node flags it, and only it, in its summary and in
// the health reports it publishes.
TEST(FusionNodeDds, ACameraThatTurnsIsFlaggedInTheHealthReport) {
  const SyntheticWorld world = OnePerson(4, 90);
  FusionNodeOptions options = TestNode(90, 120, 50);
  options.calibration_check.window_frames = 10;
  options.calibration_check.min_samples = 50;
  options.calibration_check.baseline_windows = 2;
  NodeUnderTest rig(options, world.cameras());
  dds::Topic<tcap_NodeHealth> health_topic(rig.participant());
  dds::Reader<tcap_NodeHealth> health(rig.participant(), health_topic);
  ASSERT_TRUE(rig.Start());
  const Camera& turned = world.cameras()[2];
  const Eigen::Matrix3d H =
      turned.K() * Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d(0.3, 1, 0).normalized()).toRotationMatrix() *
      turned.K().inverse();
  const FusionRunSummary summary = rig.Play(
      90,
      [&](int f) {
        const FrameDetections views = world.Frame(f).detections;
        for (int c = 0; c < 4; ++c) {
          ViewDetections view = views[c];
          if (c == 2 && f >= 40)
            for (auto& joint : view.candidates)
              for (JointCandidate& k : joint) k.pixel = (H * k.pixel.homogeneous()).hnormalized();
          rig.Send(c, static_cast<uint64_t>(f), view);
        }
      },
      std::chrono::milliseconds(40));
  ASSERT_EQ(summary.calibration.size(), 4u);
  for (size_t c = 0; c < 4; ++c) EXPECT_EQ(summary.calibration[c].moved, c == 2) << c;
  EXPECT_NEAR(static_cast<double>(summary.calibration[2].moved_at_frame), 40, 3);
  std::optional<dds::HealthReport> last;
  health.Take([&](const tcap_NodeHealth& s, const dds_sample_info_t&) { last = dds::FromWire(s); });
  ASSERT_TRUE(last.has_value());
  ASSERT_EQ(last->calibration.size(), 4u);
  EXPECT_TRUE(last->calibration[2].moved);
  EXPECT_FALSE(last->calibration[0].moved);
  EXPECT_EQ(last->calibration[2].camera, "2");
  EXPECT_GT(last->calibration[2].shift_px, 20.0);
  EXPECT_EQ(std::count_if(last->stages.begin(), last->stages.end(),
                          [](const dds::StageLatency& s) { return s.name == "calibration_check"; }),
            1);
}

}  // namespace
}  // namespace tcap
