// Loopback publish/subscribe round trips: every value that goes in comes out.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/dds/convert.h"
#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "dds_test_util.h"

namespace tcap::dds {
namespace {

using testing::LoopbackParticipant;
using testing::UniqueTopic;
using testing::WaitForData;

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

// The Shelf frame with the most candidates over all views (the richest test of the
// nested sequences), and its per-view detections.
struct ShelfFrame {
  std::vector<Camera> cameras;
  size_t frame = 0;
  FrameDetections views;
};

const ShelfFrame& Shelf() {
  static const ShelfFrame shelf = [] {
    ShelfFrame s;
    s.cameras = LoadCalibration(kShelf + "/calibration.json");
    const std::vector<FrameDetections> frames = LoadDetectionSequence(kShelf + "/detection", s.cameras);
    size_t best = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
      size_t n = 0;
      for (const ViewDetections& v : frames[f])
        for (const auto& j : v.candidates) n += j.size();
      if (n > best) best = n, s.frame = f;
    }
    s.views = frames.at(s.frame);
    return s;
  }();
  return shelf;
}

// Distinct occupancy priors in [0, 1) for every candidate of `v` and each of `persons`:
// tau[j][c][k] depends on all three indices (and the view).
void SetTau(ViewDetections* v, size_t persons, int view) {
  for (size_t j = 0; j < v->candidates.size(); ++j)
    for (size_t c = 0; c < v->candidates[j].size(); ++c) {
      std::vector<float>& t = v->candidates[j][c].tau;
      t.clear();
      for (size_t k = 0; k < persons; ++k) t.push_back(1e-5f * static_cast<float>(view * 10000 + j * 100 + c * 10 + k));
    }
}

TEST(DdsRoundTripTest, ShelfBodyDetectionsArriveWithEveryValue) {
  const ShelfFrame& shelf = Shelf();
  ASSERT_EQ(shelf.views.size(), 5u);
  Participant participant = LoopbackParticipant();
  Topic<tcap_BodyDetections> topic(participant, UniqueTopic("detections"));
  Reader<tcap_BodyDetections> reader(participant, topic);
  Writer<tcap_BodyDetections> writer(participant, topic);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(2)));

  std::vector<DetectionsMessage> sent;
  for (size_t v = 0; v < shelf.views.size(); ++v) {
    DetectionsMessage m;
    m.header = Header{static_cast<int>(v), shelf.frame, 1'000'000'000LL + static_cast<int64_t>(v), 0, "edge-" + std::to_string(v)};
    m.layout = "BODY25";
    m.view = shelf.views[v];
    m.view.tau_person_ids = {3, 7, 11};
    SetTau(&m.view, m.view.tau_person_ids.size(), static_cast<int>(v));
    Owned<tcap_BodyDetections> wire = ToWire(m);
    const int64_t before = WallClockNs();
    ASSERT_TRUE(writer.WriteStamped(*wire));
    EXPECT_GE(wire->header.send_time_ns, before);
    m.header.send_time_ns = wire->header.send_time_ns;
    sent.push_back(std::move(m));
  }

  std::vector<DetectionsMessage> received(sent.size());
  size_t count = 0;
  for (int attempt = 0; attempt < 50 && count < sent.size(); ++attempt) {
    if (!WaitForData(participant, reader)) break;
    count += reader.Take([&](const tcap_BodyDetections& s, const dds_sample_info_t& info) {
      ASSERT_TRUE(info.valid_data);
      received.at(static_cast<size_t>(s.header.camera_id)) = FromWire(s);  // copies out of the loan
    });
  }
  ASSERT_EQ(count, sent.size());

  size_t candidates = 0, paf_values = 0;
  for (size_t v = 0; v < sent.size(); ++v) {
    SCOPED_TRACE("view " + std::to_string(v));
    const DetectionsMessage& a = sent[v];
    const DetectionsMessage& b = received[v];
    EXPECT_EQ(b.header, a.header);
    EXPECT_EQ(b.layout, a.layout);
    EXPECT_EQ(b.view.tau_person_ids, a.view.tau_person_ids);
    ASSERT_EQ(b.view.candidates.size(), a.view.candidates.size());
    for (size_t j = 0; j < a.view.candidates.size(); ++j) {
      ASSERT_EQ(b.view.candidates[j].size(), a.view.candidates[j].size()) << "joint " << j;
      for (size_t c = 0; c < a.view.candidates[j].size(); ++c, ++candidates) {
        const JointCandidate& x = a.view.candidates[j][c];
        const JointCandidate& y = b.view.candidates[j][c];
        // Pixels and scores travel as floats: exactly the float rounding of the input.
        EXPECT_EQ(y.pixel.x(), static_cast<double>(static_cast<float>(x.pixel.x())));
        EXPECT_EQ(y.pixel.y(), static_cast<double>(static_cast<float>(x.pixel.y())));
        EXPECT_EQ(y.score, static_cast<double>(static_cast<float>(x.score)));
        EXPECT_EQ(y.tau, x.tau);
      }
    }
    ASSERT_EQ(b.view.pafs.size(), a.view.pafs.size());
    for (size_t k = 0; k < a.view.pafs.size(); ++k) {
      ASSERT_EQ(b.view.pafs[k].rows(), a.view.pafs[k].rows()) << "paf " << k;
      ASSERT_EQ(b.view.pafs[k].cols(), a.view.pafs[k].cols()) << "paf " << k;
      EXPECT_TRUE(b.view.pafs[k].isApprox(a.view.pafs[k].cast<float>().cast<double>(), 0.0)) << "paf " << k;
      for (Eigen::Index r = 0; r < a.view.pafs[k].rows(); ++r)
        for (Eigen::Index c = 0; c < a.view.pafs[k].cols(); ++c, ++paf_values)
          EXPECT_EQ(b.view.pafs[k](r, c), static_cast<double>(static_cast<float>(a.view.pafs[k](r, c))));
    }
  }
  // The chosen frame really exercises the nested sequences.
  EXPECT_GT(candidates, 100u);
  EXPECT_GT(paf_values, 100u);
}

TEST(DdsRoundTripTest, SkeletonsArriveWithEveryValue) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_Skeletons> topic(participant, UniqueTopic("skeletons"));
  Reader<tcap_Skeletons> reader(participant, topic);
  Writer<tcap_Skeletons> writer(participant, topic);

  SkeletonsMessage m;
  m.header = Header{-1, 42, 123456789, 0, "fusion"};
  m.layout = "BODY25";
  for (int p = 0; p < 4; ++p) {
    Skeleton3D s;
    s.id = 10 + p;
    s.joints.resize(4, 25);
    for (int j = 0; j < 25; ++j) s.joints.col(j) << 0.5 * p + 0.01 * j, -1.25 + 0.02 * j, 0.1 * j, (j % 5) * 0.25;
    m.persons.push_back(s);
  }
  Owned<tcap_Skeletons> wire = ToWire(m);
  ASSERT_TRUE(writer.WriteStamped(*wire));
  m.header.send_time_ns = wire->header.send_time_ns;
  ASSERT_TRUE(WaitForData(participant, reader));

  // Owned copies this time (the other take path).
  std::vector<Owned<tcap_Skeletons>> samples;
  std::vector<dds_sample_info_t> infos;
  ASSERT_EQ(reader.TakeInto(&samples, &infos), 1u);
  ASSERT_EQ(samples.size(), 1u);
  ASSERT_EQ(infos.size(), 1u);
  const SkeletonsMessage got = FromWire(*samples[0]);
  EXPECT_EQ(got.header, m.header);
  EXPECT_EQ(got.layout, m.layout);
  ASSERT_EQ(got.persons.size(), m.persons.size());
  for (size_t p = 0; p < m.persons.size(); ++p) {
    EXPECT_EQ(got.persons[p].id, m.persons[p].id);
    ASSERT_EQ(got.persons[p].joints.cols(), 25);
    for (int j = 0; j < 25; ++j)
      for (int r = 0; r < 4; ++r)
        EXPECT_EQ(got.persons[p].joints(r, j), static_cast<double>(static_cast<float>(m.persons[p].joints(r, j))))
            << "person " << p << " joint " << j << " row " << r;
  }
  EXPECT_EQ(reader.TakeInto(&samples), 0u);  // taken means gone
  EXPECT_TRUE(writer.WaitForAcks(std::chrono::seconds(1)));
}

TEST(DdsRoundTripTest, SeparateTopicObjectsOfOneNameConnect) {
  // Nodes create a Topic per reader or writer; the same name and type must be one topic.
  Participant participant = LoopbackParticipant();
  const std::string name = UniqueTopic("shared");
  Topic<tcap_Skeletons> for_reader(participant, name);
  Topic<tcap_Skeletons> for_writer(participant, name);
  Reader<tcap_Skeletons> reader(participant, for_reader);
  Writer<tcap_Skeletons> writer(participant, for_writer);
  const SkeletonsMessage empty;
  ASSERT_TRUE(writer.Write(*ToWire(empty)));
  ASSERT_TRUE(WaitForData(participant, reader));
  EXPECT_EQ(reader.Take([](const tcap_Skeletons&, const dds_sample_info_t&) {}), 1u);
}

TEST(DdsRoundTripTest, NodeHealthArrivesWithEveryValue) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_NodeHealth> topic(participant, UniqueTopic("health"));
  Reader<tcap_NodeHealth> reader(participant, topic);
  Writer<tcap_NodeHealth> writer(participant, topic);

  HealthReport r;
  r.node_id = "edge-3";
  r.role = "edge";
  r.last_frame_id = 901;
  r.frames = 900;
  r.fps = 29.5;
  r.stages = {{"detect", 1.5, 2.25, 3.75, 9.5, 30}, {"publish", 0.125, 0.25, 0.5, 1.0, 30}};
  r.queue_depths = {{"frames", 2}, {"masks", 0}};
  r.dropped = 5;
  r.late = 7;
  r.frames_lost = 65;
  r.counters = {{"late/cam3", 7}, {"missing/cam3", 1ull << 40}};
  r.calibration = {{"cam0", 7.5, 20.25, 1.5, 1800, false, -1}, {"cam1", 22.0, 31.5, 20.75, 2100, true, 1234567}};
  Owned<tcap_NodeHealth> wire = ToWire(r);
  ASSERT_TRUE(writer.WriteStamped(*wire));
  r.send_time_ns = wire->send_time_ns;
  EXPECT_GT(r.send_time_ns, 0);
  ASSERT_TRUE(WaitForData(participant, reader));

  std::vector<HealthReport> got;
  reader.Take([&](const tcap_NodeHealth& s, const dds_sample_info_t&) { got.push_back(FromWire(s)); });
  ASSERT_EQ(got.size(), 1u);
  const HealthReport& h = got[0];
  EXPECT_EQ(h.node_id, r.node_id);
  EXPECT_EQ(h.role, r.role);
  EXPECT_EQ(h.send_time_ns, r.send_time_ns);
  EXPECT_EQ(h.last_frame_id, r.last_frame_id);
  EXPECT_EQ(h.frames, r.frames);
  EXPECT_EQ(h.fps, r.fps);  // 29.5 is exact in float
  EXPECT_EQ(h.stages, r.stages);
  EXPECT_EQ(h.queue_depths, r.queue_depths);
  EXPECT_EQ(h.dropped, r.dropped);
  EXPECT_EQ(h.late, r.late);
  EXPECT_EQ(h.frames_lost, r.frames_lost);
  EXPECT_EQ(h.counters, r.counters);
  EXPECT_EQ(h.calibration, r.calibration);  // the values are exact in float
}

// The types without C++ counterparts yet go through the raw structs: this checks that the
// IDL, the generated descriptors and the keyed/nested layouts work end to end.
TEST(DdsRoundTripTest, MasksPartsAndBodyModelsArrive) {
  Participant participant = LoopbackParticipant();
  Topic<tcap_VisibilityMask> mask_topic(participant, UniqueTopic("masks"));
  Topic<tcap_PartObservations> part_topic(participant, UniqueTopic("parts"));
  Topic<tcap_BodyModels> model_topic(participant, UniqueTopic("models"));
  Reader<tcap_VisibilityMask> mask_reader(participant, mask_topic);
  Reader<tcap_PartObservations> part_reader(participant, part_topic);
  Reader<tcap_BodyModels> model_reader(participant, model_topic);
  Writer<tcap_VisibilityMask> mask_writer(participant, mask_topic);
  Writer<tcap_PartObservations> part_writer(participant, part_topic);
  Writer<tcap_BodyModels> model_writer(participant, model_topic);

  Owned<tcap_VisibilityMask> mask;
  ToWire(Header{2, 5, 0, 0, "fusion"}, &mask->header);
  mask->width = 64, mask->height = 48, mask->scale = 0.125f, mask->encoding = tcap_MASK_RAW;
  mask->falloff_radius = 8.0f, mask->falloff_power = 2.0f;
  AllocSequence(&mask->person_ids, 2)[1] = 9;
  uint8_t* labels = AllocSequence(&mask->labels, 64 * 48);
  for (int i = 0; i < 64 * 48; ++i) labels[i] = static_cast<uint8_t>(i % 3);
  ASSERT_TRUE(mask_writer.WriteStamped(*mask));

  Owned<tcap_PartObservations> parts;
  ToWire(Header{2, 5, 0, 0, "edge-2"}, &parts->header);
  tcap_PartObservation* part = AllocSequence(&parts->parts, 1);
  part->person_id = 4, part->kind = tcap_PART_HAND_RIGHT, part->box = {10, 20, 30, 40}, part->zeta = 0.75f, part->xi = 0.5f;
  AllocSequence(&part->keypoints, 21)[20] = {1.5f, 2.5f, 0.25f};
  AllocSequence(&part->pose, 45)[44] = -0.5f;
  ASSERT_TRUE(part_writer.WriteStamped(*parts));

  Owned<tcap_BodyModels> models;
  ToWire(Header{-1, 5, 0, 0, "fusion"}, &models->header);
  tcap_BodyModel* model = AllocSequence(&models->persons, 1);
  model->id = 4, model->face_confidence = 0.5f;
  AllocSequence(&model->betas, 10)[9] = 1.25f;
  AllocSequence(&model->right_hand_pose, 45)[0] = 0.125f;
  AllocSequence(&model->joints, 55)[54] = {1, 2, 3, 1};
  ASSERT_TRUE(model_writer.WriteStamped(*models));

  ASSERT_TRUE(WaitForData(participant, mask_reader));
  ASSERT_TRUE(WaitForData(participant, part_reader));
  ASSERT_TRUE(WaitForData(participant, model_reader));
  size_t n = mask_reader.Take([](const tcap_VisibilityMask& m, const dds_sample_info_t&) {
    EXPECT_EQ(m.header.camera_id, 2);
    EXPECT_EQ(m.width * m.height, 64 * 48);
    EXPECT_EQ(m.scale, 0.125f);
    EXPECT_EQ(m.falloff_radius, 8.0f);
    EXPECT_EQ(m.falloff_power, 2.0f);
    ASSERT_EQ(m.labels._length, 64u * 48u);
    for (uint32_t i = 0; i < m.labels._length; ++i) ASSERT_EQ(m.labels._buffer[i], i % 3) << i;
    ASSERT_EQ(m.person_ids._length, 2u);
    EXPECT_EQ(m.person_ids._buffer[1], 9);
  });
  EXPECT_EQ(n, 1u);
  n = part_reader.Take([](const tcap_PartObservations& p, const dds_sample_info_t&) {
    ASSERT_EQ(p.parts._length, 1u);
    const tcap_PartObservation& o = p.parts._buffer[0];
    EXPECT_EQ(o.person_id, 4);
    EXPECT_EQ(o.kind, tcap_PART_HAND_RIGHT);
    EXPECT_EQ(o.box.x_max, 30.0f);
    EXPECT_EQ(o.zeta, 0.75f);
    EXPECT_EQ(o.xi, 0.5f);
    ASSERT_EQ(o.keypoints._length, 21u);
    EXPECT_EQ(o.keypoints._buffer[20].y, 2.5f);
    ASSERT_EQ(o.pose._length, 45u);
    EXPECT_EQ(o.pose._buffer[44], -0.5f);
  });
  EXPECT_EQ(n, 1u);
  n = model_reader.Take([](const tcap_BodyModels& b, const dds_sample_info_t&) {
    ASSERT_EQ(b.persons._length, 1u);
    const tcap_BodyModel& m = b.persons._buffer[0];
    EXPECT_EQ(m.id, 4);
    EXPECT_EQ(m.face_confidence, 0.5f);
    ASSERT_EQ(m.betas._length, 10u);
    EXPECT_EQ(m.betas._buffer[9], 1.25f);
    EXPECT_EQ(m.right_hand_pose._buffer[0], 0.125f);
    ASSERT_EQ(m.joints._length, 55u);
    EXPECT_EQ(m.joints._buffer[54].z, 3.0f);
    EXPECT_EQ(m.global_orient._length, 0u);
  });
  EXPECT_EQ(n, 1u);
}

}  // namespace
}  // namespace tcap::dds
