// The QoS presets behave as documented in common/dds/qos.h.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/dds/convert.h"
#include "common/io/calibration_io.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using testing::LoopbackParticipant;
using testing::UniqueTopic;
using testing::WaitForData;

Owned<tcap_VisibilityMask> Mask(int camera, uint64_t frame) {
  Owned<tcap_VisibilityMask> m;
  ToWire(Header{camera, frame, 0, 0, "fusion"}, &m->header);
  m->width = 32, m->height = 32;
  uint8_t* labels = AllocSequence(&m->labels, 32 * 32);
  labels[0] = static_cast<uint8_t>(frame);
  return m;
}

TEST(DdsQosTest, TransientLocalCalibrationReachesLateReader) {
  const std::vector<Camera> cameras = LoadCalibration(std::string(TCAP_SHARED_DIR) + "/data/shelf/calibration.json");
  ASSERT_GE(cameras.size(), 2u);
  Participant participant = LoopbackParticipant();
  Topic<tcap_CameraCalibration> topic(participant, UniqueTopic("calibration"));
  Writer<tcap_CameraCalibration> writer(participant, topic);
  // An older calibration of camera 1 first: keep-last 1 per camera must replay only the newest.
  ASSERT_TRUE(writer.Write(*ToWire(cameras[0], Header{1, 0, 0, 0, "config"})));
  for (size_t c = 0; c < cameras.size(); ++c)
    ASSERT_TRUE(writer.Write(*ToWire(cameras[c], Header{static_cast<int>(c), 0, 0, 0, "config"})));

  // The reader joins only now.
  Reader<tcap_CameraCalibration> reader(participant, topic);
  std::vector<Camera> got;
  std::vector<int> ids;
  for (int attempt = 0; attempt < 50 && got.size() < cameras.size(); ++attempt) {
    if (!WaitForData(participant, reader)) break;
    reader.Take([&](const tcap_CameraCalibration& s, const dds_sample_info_t&) {
      ids.push_back(s.header.camera_id);
      got.push_back(FromWire(s));
    });
  }
  ASSERT_EQ(got.size(), cameras.size()) << "the late reader must get the newest calibration of every camera, once";
  for (size_t i = 0; i < got.size(); ++i) {
    const Camera& want = cameras.at(static_cast<size_t>(ids[i]));
    EXPECT_EQ(got[i].name(), want.name());
    EXPECT_EQ(got[i].K(), want.K());  // doubles: exact
    EXPECT_EQ(got[i].cam_from_world(), want.cam_from_world());
    EXPECT_EQ(got[i].width(), want.width());
    EXPECT_EQ(got[i].height(), want.height());
    EXPECT_EQ(got[i].distortion(), want.distortion());
  }
}

TEST(DdsQosTest, VolatileDetectionsDoNotReachLateReader) {
  // The contrast to the test above: without transient-local nothing is replayed.
  Participant participant = LoopbackParticipant();
  Topic<tcap_VisibilityMask> topic(participant, UniqueTopic("volatile"));
  Writer<tcap_VisibilityMask> writer(participant, topic);
  ASSERT_TRUE(writer.Write(*Mask(0, 1)));
  Reader<tcap_VisibilityMask> reader(participant, topic);
  EXPECT_FALSE(WaitForData(participant, reader, std::chrono::milliseconds(200)));
}

TEST(DdsQosTest, BestEffortKeepLastOneGivesSlowReaderOnlyTheNewest) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_VisibilityMask> topic(participant, UniqueTopic("masks"));
  Reader<tcap_VisibilityMask> reader(participant, topic);
  Writer<tcap_VisibilityMask> writer(participant, topic);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(2)));
  // A burst for camera 0 while the reader is not reading, and one mask for camera 1.
  for (uint64_t f = 1; f <= 20; ++f) ASSERT_TRUE(writer.Write(*Mask(0, f)));
  ASSERT_TRUE(writer.Write(*Mask(1, 7)));
  ASSERT_TRUE(WaitForData(participant, reader));

  std::vector<std::pair<int, uint64_t>> got;
  reader.Take([&](const tcap_VisibilityMask& m, const dds_sample_info_t&) {
    got.emplace_back(m.header.camera_id, m.header.frame_id);
    EXPECT_EQ(m.labels._buffer[0], static_cast<uint8_t>(m.header.frame_id));
  });
  std::sort(got.begin(), got.end());
  // Keep-last 1 is per instance (camera): the newest of each, nothing older.
  const std::vector<std::pair<int, uint64_t>> want = {{0, 20}, {1, 7}};
  EXPECT_EQ(got, want);
}

TEST(DdsQosTest, ReliableKeepLastFourLosesOnlyTheOldest) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_Skeletons> topic(participant, UniqueTopic("skeletons"));
  Reader<tcap_Skeletons> reader(participant, topic);
  Writer<tcap_Skeletons> writer(participant, topic);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(2)));
  for (uint64_t f = 1; f <= 10; ++f) {
    SkeletonsMessage m;
    m.header.frame_id = f;
    ASSERT_TRUE(writer.Write(*ToWire(m)));
  }
  ASSERT_TRUE(WaitForData(participant, reader));
  std::vector<uint64_t> frames;
  reader.Take([&](const tcap_Skeletons& s, const dds_sample_info_t&) { frames.push_back(s.header.frame_id); });
  // A slow reader loses the oldest frames, never the newest, and the writer never blocked.
  EXPECT_EQ(frames, (std::vector<uint64_t>{7, 8, 9, 10}));
}

TEST(DdsQosTest, PresetsSetTheDocumentedPolicies) {
  struct Expect {
    QosPreset preset;
    dds_reliability_kind_t reliability;
    dds_durability_kind_t durability;
    int32_t depth;
  };
  const Expect table[] = {
      {QosPreset::kCalibration, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 1},
      {QosPreset::kDetections, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL, 4},
      {QosPreset::kSkeletons, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 4},
      {QosPreset::kPartObservations, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 4},
      {QosPreset::kBodyModels, DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE, 8},
      {QosPreset::kMasks, DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1},
      {QosPreset::kHealth, DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE, 1},
  };
  for (const Expect& e : table) {
    SCOPED_TRACE(std::string(PresetName(e.preset)));
    const Qos qos = MakeQos(e.preset);
    dds_reliability_kind_t rel;
    dds_duration_t blocking;
    ASSERT_TRUE(dds_qget_reliability(qos.get(), &rel, &blocking));
    EXPECT_EQ(rel, e.reliability);
    if (rel == DDS_RELIABILITY_RELIABLE) {
      EXPECT_LE(blocking, DDS_MSECS(100));  // never blocks long
    }
    dds_durability_kind_t dur;
    ASSERT_TRUE(dds_qget_durability(qos.get(), &dur));
    EXPECT_EQ(dur, e.durability);
    dds_history_kind_t hist;
    int32_t depth;
    ASSERT_TRUE(dds_qget_history(qos.get(), &hist, &depth));
    EXPECT_EQ(hist, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(depth, e.depth);
    dds_duration_t deadline;
    const bool has_deadline = dds_qget_deadline(qos.get(), &deadline);
    EXPECT_EQ(has_deadline, e.preset == QosPreset::kHealth);
    if (has_deadline) {
      EXPECT_EQ(deadline, kHealthDeadline);
    }
  }
}

TEST(DdsQosTest, HealthWritersAndReadersMatch) {
  // Deadline and liveliness must be compatible between the preset's writer and reader.
  Participant participant = LoopbackParticipant();
  Topic<tcap_NodeHealth> topic(participant, UniqueTopic("health"));
  Reader<tcap_NodeHealth> reader(participant, topic);
  Writer<tcap_NodeHealth> writer(participant, topic);
  EXPECT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(2)));
  EXPECT_TRUE(reader.WaitForWriters(1, std::chrono::seconds(2)));
  EXPECT_EQ(writer.MatchedReaders(), 1);
}

}  // namespace
}  // namespace tcap::dds
