// Camera partitions (common/dds/topics.h): the name of each camera's partition, and that a
// camera's readers get only the samples written in its partition.

#include <gtest/gtest.h>

#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using testing::LoopbackParticipant;
using testing::UniqueTopic;
using testing::WaitForData;

TEST(CameraPartition, IsTheCameraNameWithEveryOtherCharacterEscaped) {
  EXPECT_EQ(CameraPartition("0"), "camera_0");
  EXPECT_EQ(CameraPartition("cam-1.left_2"), "camera_cam-1.left_2");
  // Wildcards, XML and '%' itself are escaped, so distinct names keep distinct partitions.
  EXPECT_EQ(CameraPartition("a*b?"), "camera_a%2Ab%3F");
  EXPECT_EQ(CameraPartition("<x> %"), "camera_%3Cx%3E%20%25");
  EXPECT_NE(CameraPartition("a%2A"), CameraPartition("a*"));
}

TEST(CameraPartition, CameraQosIsThePresetInThatPartition) {
  const Qos qos = CameraQos<tcap_BodyDetections>("cam 3");
  uint32_t n = 0;
  char** names = nullptr;
  ASSERT_TRUE(dds_qget_partition(qos.get(), &n, &names));
  ASSERT_EQ(n, 1u);
  EXPECT_STREQ(names[0], "camera_cam%203");
  for (uint32_t i = 0; i < n; ++i) dds_free(names[i]);
  dds_free(names);
  dds_reliability_kind_t reliability;
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, nullptr));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);  // the detections preset's
}

TEST(CameraPartition, AReaderGetsOnlyItsCamerasSamples) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_BodyDetections> topic(participant, UniqueTopic("partitioned"));
  Reader<tcap_BodyDetections> reader_a(participant, topic, CameraQos<tcap_BodyDetections>("a"));
  Writer<tcap_BodyDetections> writer_a(participant, topic, CameraQos<tcap_BodyDetections>("a"));
  Writer<tcap_BodyDetections> writer_b(participant, topic, CameraQos<tcap_BodyDetections>("b"));
  ASSERT_TRUE(writer_a.WaitForReaders(1, std::chrono::seconds(2)));
  EXPECT_EQ(writer_b.MatchedReaders(), 0);
  Owned<tcap_BodyDetections> sample;
  ToWire(Header{1, 5, 0, 0, "b"}, &sample->header);
  ASSERT_TRUE(writer_b.Write(*sample));
  ToWire(Header{0, 5, 0, 0, "a"}, &sample->header);
  ASSERT_TRUE(writer_a.Write(*sample));
  ASSERT_TRUE(WaitForData(participant, reader_a));
  std::vector<std::string> got;
  reader_a.Take([&](const tcap_BodyDetections& s, const dds_sample_info_t&) { got.emplace_back(s.header.node_id); });
  EXPECT_EQ(got, std::vector<std::string>{"a"});
}

}  // namespace
}  // namespace tcap::dds
