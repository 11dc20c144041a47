// Hand and face part observations over DDS: the conversion keeps every value (to 32-bit
// float precision), every validation error names its field, and samples cross a real
// loopback participant.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/error_message.h"
#include <unistd.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/dds/convert.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::UniqueTopic;
using testing::WaitForData;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A domain id of its own for this file's loopback test: the same [1, 200] range as
// TestDomainId() (Cyclone's port mapping with the loopback config's participant indices
// ends at 232), shifted by half the range, because ctest starts the tests of this binary
// as processes with neighbouring PIDs and TestDomainId() maps those to neighbouring ids.
// Topic names are unique per process as well, so even a shared domain cannot mix samples.
dds_domainid_t PartsDomainId() { return 1 + static_cast<dds_domainid_t>((getpid() + 100) % 200); }

// x rounded to a 32-bit float, as the wire carries it. Through a volatile: GCC 12's SLP
// vectoriser (-O2 and up) folds two neighbouring double -> float -> double round trips,
// such as a box's x and y, into plain copies, which would make the expected values
// unrounded.
double F(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

// A hand with a regressor output, or without one; values not exact in float.
PartObservation Hand(int view, int person, BodyPart side, bool regressed) {
  PartObservation p;
  p.view = view;
  p.person_id = person;
  p.part = side;
  p.box = PixelBox{100.1 + person, 200.3, 40.7, 38.9};
  p.keypoints.resize(3, 21);
  for (int k = 0; k < 21; ++k) p.keypoints.col(k) << 101.3 + 1.7 * k, 201.9 + 0.3 * k, (k % 7) / 6.0;
  if (regressed) {
    p.regressed_pose.resize(45);
    for (int i = 0; i < 45; ++i) p.regressed_pose(i) = 0.01 * i - 0.2 + 1.0 / 3;
    p.regressed_orientation << 0.1, -2.9, 1.0 / 7;
  }
  p.zeta = 0.8125 + 1e-9;
  p.xi = 1.0 / 3;
  return p;
}

// A face: 68 landmarks, no pose, no orientation.
PartObservation Face(int view, int person) {
  PartObservation p;
  p.view = view;
  p.person_id = person;
  p.part = BodyPart::kFace;
  p.box = PixelBox{300.25, 80.5, 64.1, 70.3};
  p.keypoints.resize(3, 68);
  for (int k = 0; k < 68; ++k) p.keypoints.col(k) << 301.1 + 0.9 * k, 81.7 + 1.1 * (k % 17), k % 2 ? 1.0 : 0.0;
  p.zeta = 0.0;
  p.xi = 1.0;
  return p;
}

// Camera `view`'s message of frame 7: two hands (one regressed, one not) and a face.
PartObservationsMessage Message(int view = 2) {
  PartObservationsMessage m;
  m.header = Header{view, 7, 1'700'000'000'123'456'789LL, 0, "edge-" + std::to_string(view)};
  m.parts = {Hand(view, 3, BodyPart::kLeftHand, true), Hand(view, 3, BodyPart::kRightHand, false), Face(view, -1)};
  return m;
}

// What the receiver must get for `p`: every number rounded to float, the box through its
// corners.
PartObservation AsReceived(const PartObservation& p) {
  PartObservation q = p;
  q.box.x = F(p.box.x);
  q.box.y = F(p.box.y);
  q.box.width = F(p.box.x + p.box.width) - F(p.box.x);
  q.box.height = F(p.box.y + p.box.height) - F(p.box.y);
  q.keypoints = p.keypoints.cast<float>().cast<double>();
  q.regressed_pose = p.regressed_pose.cast<float>().cast<double>();
  q.regressed_orientation = p.regressed_orientation.cast<float>().cast<double>();
  q.zeta = F(p.zeta);
  q.xi = F(p.xi);
  return q;
}

// Expects `a` and `b` to be equal field by field, exactly.
void ExpectSamePart(const PartObservation& a, const PartObservation& b, const std::string& what) {
  EXPECT_EQ(a.view, b.view) << what;
  EXPECT_EQ(a.person_id, b.person_id) << what;
  EXPECT_EQ(a.part, b.part) << what;
  EXPECT_EQ(a.box.x, b.box.x) << what;
  EXPECT_EQ(a.box.y, b.box.y) << what;
  EXPECT_EQ(a.box.width, b.box.width) << what;
  EXPECT_EQ(a.box.height, b.box.height) << what;
  ASSERT_EQ(a.keypoints.cols(), b.keypoints.cols()) << what;
  EXPECT_EQ(a.keypoints, b.keypoints) << what;
  ASSERT_EQ(a.regressed_pose.size(), b.regressed_pose.size()) << what;
  EXPECT_EQ(a.regressed_pose, b.regressed_pose) << what;
  EXPECT_EQ(a.regressed_orientation, b.regressed_orientation) << what;
  EXPECT_EQ(a.zeta, b.zeta) << what;
  EXPECT_EQ(a.xi, b.xi) << what;
}

// Expects `got` to be what a receiver of `sent` must see.
void ExpectReceived(const PartObservationsMessage& got, const PartObservationsMessage& sent) {
  EXPECT_EQ(got.header, sent.header);
  ASSERT_EQ(got.parts.size(), sent.parts.size());
  for (size_t i = 0; i < sent.parts.size(); ++i)
    ExpectSamePart(got.parts[i], AsReceived(sent.parts[i]), "part " + std::to_string(i));
}

template <typename F>
std::string MalformedOf(F&& f) {
  return tcap::testing::ErrorMessage<MalformedSample>(f);
}

TEST(DdsPartObservationsTest, ConversionRoundTripKeepsEveryValue) {
  const PartObservationsMessage m = Message();
  const Owned<tcap_PartObservations> wire = ToWire(m);
  EXPECT_EQ(wire->header.camera_id, 2);
  EXPECT_EQ(wire->header.frame_id, 7u);
  EXPECT_EQ(wire->header.capture_time_ns, m.header.capture_time_ns);
  ASSERT_EQ(wire->parts._length, 3u);
  const tcap_PartObservation* w = wire->parts._buffer;
  EXPECT_EQ(w[0].kind, tcap_PART_HAND_LEFT);
  EXPECT_EQ(w[1].kind, tcap_PART_HAND_RIGHT);
  EXPECT_EQ(w[2].kind, tcap_PART_FACE);
  // (x, y, width, height) goes out as corners.
  const PixelBox& hand = m.parts[0].box;
  const PixelBox& face = m.parts[2].box;
  EXPECT_EQ(w[0].box.x_min, static_cast<float>(hand.x));
  EXPECT_EQ(w[0].box.y_min, static_cast<float>(hand.y));
  EXPECT_EQ(w[0].box.x_max, static_cast<float>(hand.x + hand.width));
  EXPECT_EQ(w[2].box.y_max, static_cast<float>(face.y + face.height));
  EXPECT_EQ(w[0].keypoints._length, 21u);
  EXPECT_EQ(w[2].keypoints._length, 68u);
  EXPECT_EQ(w[0].pose._length, 45u);
  EXPECT_EQ(w[1].pose._length, 0u);
  EXPECT_EQ(w[2].pose._length, 0u);
  // The orientation travels with the regressed pose and is empty for faces.
  ASSERT_EQ(w[0].orientation._length, 3u);
  EXPECT_EQ(w[0].orientation._buffer[1], -2.9f);
  EXPECT_EQ(w[1].orientation._length, 0u);
  EXPECT_EQ(w[2].orientation._length, 0u);
  EXPECT_EQ(w[2].person_id, -1);

  ExpectReceived(FromWire(*wire), m);

  // No parts is a valid sample too (the edge saw no hand or face).
  PartObservationsMessage empty;
  empty.header = Header{0, 9, 5, 0, "edge-0"};
  const PartObservationsMessage back = FromWire(*ToWire(empty));
  EXPECT_EQ(back.header, empty.header);
  EXPECT_TRUE(back.parts.empty());
}

TEST(DdsPartObservationsTest, NonZeroOrientationWithoutPoseIsKept) {
  PartObservationsMessage m = Message();
  m.parts[1].regressed_orientation << 0.0, 0.5, -0.25;
  const Owned<tcap_PartObservations> wire = ToWire(m);
  ASSERT_EQ(wire->parts._buffer[1].orientation._length, 3u);
  ExpectReceived(FromWire(*wire), m);
}

TEST(DdsPartObservationsTest, EveryValidationErrorNamesItsField) {
  struct Case {
    std::function<void(PartObservation*)> mutate;
    std::string field;
  };
  const std::vector<Case> cases = {
      {[](auto* p) { p->view = 4; }, "part 1 view: 4"},
      {[](auto* p) { p->part = static_cast<BodyPart>(7); }, "part 1 kind: 7"},
      {[](auto* p) { p->person_id = -2; }, "part 1 person_id: -2"},
      {[](auto* p) { p->keypoints.conservativeResize(3, 20); }, "part 1 keypoints: 20 keypoints, a right_hand has 21"},
      {[](auto* p) { p->part = BodyPart::kFace; }, "part 1 keypoints: 21 keypoints, a face has 68"},
      {[](auto* p) { p->keypoints(0, 3) = kNaN; }, "part 1 keypoint 3 x"},
      {[](auto* p) { p->keypoints(1, 4) = -kInf; }, "part 1 keypoint 4 y"},
      {[](auto* p) { p->keypoints(2, 5) = 1.5; }, "part 1 keypoint 5 score"},
      {[](auto* p) { p->keypoints(2, 6) = -0.01; }, "part 1 keypoint 6 score"},
      {[](auto* p) { p->regressed_pose = Eigen::VectorXd::Zero(44); }, "part 1 pose: 44 values"},
      {[](auto* p) { p->regressed_pose = Eigen::VectorXd::Constant(45, kInf); }, "part 1 pose value 0"},
      {[](auto* p) { p->regressed_orientation(2) = kNaN; }, "part 1 orientation value 2"},
      {[](auto* p) { p->zeta = 1.0001; }, "part 1 zeta"},
      {[](auto* p) { p->zeta = kNaN; }, "part 1 zeta"},
      {[](auto* p) { p->xi = -0.5; }, "part 1 xi"},
      {[](auto* p) { p->box.x = kNaN; }, "part 1 box x"},
      {[](auto* p) { p->box.y = 1e300; }, "part 1 box y"},  // finite, but not as a float
      {[](auto* p) { p->box.width = -1; }, "part 1 box: width -1"},
      {[](auto* p) { p->box.height = kInf; }, "part 1 box height"},
      {[](auto* p) { p->box.x = 3e38, p->box.width = 3e38; }, "part 1 box x_max"},
  };
  for (const Case& c : cases) {
    PartObservationsMessage m = Message();
    c.mutate(&m.parts[1]);
    const std::string error = MalformedOf([&] { ToWire(m); });
    EXPECT_THAT(error, AllOf(HasSubstr("PartObservations (camera 2, frame 7)"), HasSubstr(c.field))) << c.field;
    EXPECT_EQ(MalformedOf([&] { ValidatePartObservations(m); }), error);
  }
  // The edge values: scores of exactly 0 and 1, person -1, an empty box.
  PartObservationsMessage edge = Message();
  edge.parts[0].zeta = 0.0, edge.parts[0].xi = 1.0, edge.parts[0].person_id = -1;
  edge.parts[0].box.width = edge.parts[0].box.height = 0.0;
  EXPECT_NO_THROW(ValidatePartObservations(edge));
}

TEST(DdsPartObservationsTest, MalformedReceivedSamplesNameTheirField) {
  struct Case {
    std::function<void(tcap_PartObservation*)> tamper;
    std::string field;
  };
  // Each tampers part 0 of an otherwise valid sample, as a foreign or broken writer could.
  // Shortened sequences keep their buffers: Owned frees by buffer, not by length.
  const std::vector<Case> cases = {
      {[](auto* w) { w->kind = static_cast<tcap_PartKind>(7); }, "part 0 kind: 7 is not PART_HAND_LEFT"},
      {[](auto* w) { w->keypoints._length = 20; }, "part 0 keypoints: 20 keypoints, a left_hand has 21"},
      {[](auto* w) { w->kind = tcap_PART_FACE; }, "part 0 keypoints: 21 keypoints, a face has 68"},
      {[](auto* w) { w->pose._length = 44; }, "part 0 pose: 44 values"},
      {[](auto* w) { w->orientation._length = 2; }, "part 0 orientation: 2 values"},
      {[](auto* w) { w->person_id = -5; }, "part 0 person_id: -5"},
      {[](auto* w) { w->keypoints._buffer[0].score = 2.0f; }, "part 0 keypoint 0 score"},
      {[](auto* w) { w->keypoints._buffer[9].x = std::numeric_limits<float>::quiet_NaN(); }, "part 0 keypoint 9 x"},
      {[](auto* w) { w->pose._buffer[3] = std::numeric_limits<float>::infinity(); }, "part 0 pose value 3"},
      {[](auto* w) { w->orientation._buffer[0] = std::numeric_limits<float>::quiet_NaN(); },
       "part 0 orientation value 0"},
      {[](auto* w) { w->zeta = -1.0f; }, "part 0 zeta"},
      {[](auto* w) { w->xi = std::numeric_limits<float>::quiet_NaN(); }, "part 0 xi"},
      {[](auto* w) { w->box.x_max = w->box.x_min - 1.0f; }, "part 0 box: width -1"},
      {[](auto* w) { w->box.y_min = std::numeric_limits<float>::infinity(); }, "part 0 box y"},
  };
  for (const Case& c : cases) {
    Owned<tcap_PartObservations> wire = ToWire(Message());
    c.tamper(&wire->parts._buffer[0]);
    EXPECT_THAT(MalformedOf([&] { FromWire(*wire); }),
                AllOf(HasSubstr("PartObservations (camera 2, frame 7)"), HasSubstr(c.field)))
        << c.field;
  }
  // Far more parts than any rig has persons: refused before anything is converted.
  Owned<tcap_PartObservations> flood;
  ToWire(Header{1, 3, 0, 0, "edge-1"}, &flood->header);
  AllocSequence(&flood->parts, 3 * 1024 + 1);
  EXPECT_THAT(MalformedOf([&] { FromWire(*flood); }), HasSubstr("parts: 3073 observations, at most 3072"));
}

TEST(DdsPartObservationsTest, LongNodeIdIsRefusedNotTruncated) {
  PartObservationsMessage m = Message();
  m.header.node_id = std::string(64, 'x');
  EXPECT_THROW(ToWire(m), std::invalid_argument);
}

TEST(DdsPartObservationsTest, TopicUsesThePartObservationsPreset) {
  using Traits = TopicTraits<tcap_PartObservations>;
  EXPECT_EQ(Traits::kName, topic_names::kPartObservations);
  EXPECT_EQ(Traits::kQos, QosPreset::kPartObservations);
  const Qos qos = MakeQos(Traits::kQos);
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(blocking, kMaxBlockingTime);
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 4);  // like the body detections
}

TEST(DdsPartObservationsTest, LoopbackRoundTripThroughAParticipant) {
  Participant participant(PartsDomainId(), LoopbackConfigXml());
  Topic<tcap_PartObservations> topic(participant, UniqueTopic("part_observations"));
  Reader<tcap_PartObservations> reader(participant, topic);
  Writer<tcap_PartObservations> writer(participant, topic);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(2)));

  // Three views of one frame (keyed by camera), the last one without parts.
  std::vector<PartObservationsMessage> sent;
  for (int view = 0; view < 3; ++view) {
    PartObservationsMessage m = Message(view);
    if (view == 2) m.parts.clear();
    Owned<tcap_PartObservations> wire = ToWire(m);
    const int64_t before = WallClockNs();
    ASSERT_TRUE(writer.WriteStamped(*wire));
    EXPECT_GE(wire->header.send_time_ns, before);
    m.header.send_time_ns = wire->header.send_time_ns;
    sent.push_back(std::move(m));
  }

  std::vector<PartObservationsMessage> received(sent.size());
  size_t count = 0;
  for (int attempt = 0; attempt < 50 && count < sent.size(); ++attempt) {
    if (!WaitForData(participant, reader)) break;
    count += reader.Take([&](const tcap_PartObservations& s, const dds_sample_info_t& info) {
      ASSERT_TRUE(info.valid_data);
      received.at(static_cast<size_t>(s.header.camera_id)) = FromWire(s);  // copies out of the loan
    });
  }
  ASSERT_EQ(count, sent.size());
  for (size_t v = 0; v < sent.size(); ++v) {
    SCOPED_TRACE("view " + std::to_string(v));
    ExpectReceived(received[v], sent[v]);
  }
  EXPECT_TRUE(writer.WaitForAcks(std::chrono::seconds(1)));
}

}  // namespace
}  // namespace tcap::dds
