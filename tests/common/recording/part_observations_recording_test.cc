// Hand and face part observations in recordings: written between body detections and
// skeletons, read back bit for bit per frame and view, absent from older recordings,
// and cut or damaged files handled like the other sample records.

#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <bit>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include "common/io/io_error.h"
#include "common/recording/recording_format.h"
#include "tests/support/error_message.h"
#include "tests/common/recording/recording_test_util.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing_rec::Bits;
using testing_rec::CaptureNs;
using testing_rec::ExpectSamePeople;
using testing_rec::ExpectSameView;
using testing_rec::Forge;
using testing_rec::ScratchDir;
using testing_rec::Shelf;

constexpr int kCameras = 5;

/// When the edge of `camera` sent the parts of `frame` (after its detections).
std::int64_t PartsSendNs(std::int64_t frame, int camera) { return testing_rec::SendNs(frame, camera) + 1'000; }

/// Camera `c`'s parts of frame `f`: a regressed left hand, a right hand without regressor
/// output and a face. Frame 1 camera 2 carries values only a bit-exact store keeps.
std::vector<PartObservation> TestParts(int f, int c) {
  std::vector<PartObservation> parts;
  for (BodyPart kind : {BodyPart::kLeftHand, BodyPart::kRightHand, BodyPart::kFace}) {
    PartObservation p;
    p.view = c;
    p.person_id = f * 10 + c;
    p.part = kind;
    p.box = PixelBox{10.0 * c + 1.0 / 3, 20.0 * f + 1.0 / 7, 40 + 0.1 * f, 50 + 0.01 * c};
    const int n = BodyPartKeypointCount(kind);
    p.keypoints.resize(3, n);
    for (int k = 0; k < n; ++k) p.keypoints.col(k) << p.box.x + 0.37 * k, p.box.y + 1.0 / (k + 3), (k % 5) * 0.2 + 1e-3 * f;
    if (kind == BodyPart::kLeftHand) {
      p.regressed_pose.resize(45);
      for (int i = 0; i < 45; ++i) p.regressed_pose(i) = 0.01 * i - 1.0 / (f + 3);
      p.regressed_orientation << 0.1 * c, -1.0 / (f + 2), 1.0 / 3;
    }
    p.zeta = 1.0 / (2 + f + c);
    p.xi = kind == BodyPart::kFace ? 0.0 : 0.5 + 1e-9 * c;
    parts.push_back(p);
  }
  if (f == 1 && c == 2) {
    parts[0].keypoints(0, 0) = -0.0;
    parts[0].keypoints(1, 0) = std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beefULL});
    parts[0].regressed_pose(3) = std::numeric_limits<double>::denorm_min();
    parts[0].zeta = -std::numeric_limits<double>::infinity();
    parts[2].person_id = -1;
  }
  return parts;
}

/// Expects two part lists to be identical bit for bit.
void ExpectSameParts(const std::vector<PartObservation>& a, const std::vector<PartObservation>& b,
                     const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string at = what + " part " + std::to_string(i);
    const PartObservation &x = a[i], &y = b[i];
    EXPECT_EQ(x.view, y.view) << at;
    EXPECT_EQ(x.person_id, y.person_id) << at;
    EXPECT_EQ(x.part, y.part) << at;
    EXPECT_EQ(Bits(x.box.x), Bits(y.box.x)) << at;
    EXPECT_EQ(Bits(x.box.y), Bits(y.box.y)) << at;
    EXPECT_EQ(Bits(x.box.width), Bits(y.box.width)) << at;
    EXPECT_EQ(Bits(x.box.height), Bits(y.box.height)) << at;
    ASSERT_EQ(x.keypoints.cols(), y.keypoints.cols()) << at;
    for (Eigen::Index k = 0; k < x.keypoints.size(); ++k)
      ASSERT_EQ(Bits(x.keypoints.data()[k]), Bits(y.keypoints.data()[k])) << at << " keypoint value " << k;
    ASSERT_EQ(x.regressed_pose.size(), y.regressed_pose.size()) << at;
    for (Eigen::Index k = 0; k < x.regressed_pose.size(); ++k)
      ASSERT_EQ(Bits(x.regressed_pose(k)), Bits(y.regressed_pose(k))) << at << " pose value " << k;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(Bits(x.regressed_orientation(k)), Bits(y.regressed_orientation(k))) << at;
    EXPECT_EQ(Bits(x.zeta), Bits(y.zeta)) << at;
    EXPECT_EQ(Bits(x.xi), Bits(y.xi)) << at;
  }
}

/// Whether the mixed recording has a parts sample for (frame, camera): frame 2 camera 3
/// sent none.
bool HasPartsSample(int f, int c) { return !(f == 2 && c == 3); }
/// What the mixed recording holds for (frame, camera): nothing for frame 2 camera 3, an
/// empty sample for frame 1 camera 4, TestParts otherwise.
std::vector<PartObservation> ExpectedParts(int f, int c) {
  if (!HasPartsSample(f, c) || (f == 1 && c == 4)) return {};
  return TestParts(f, c);
}

/// Writes `frames` Shelf frames: per camera its detections then its parts, then the
/// frame's skeletons; at the end a repeated parts sample for frame 0 camera 1 (other
/// content, which readers per frame must ignore).
void WriteMixed(const std::string& path, int frames) {
  RecordingWriter writer(path, Shelf().cameras, Body25Layout(), {false});
  for (int f = 0; f < frames; ++f) {
    for (int c = 0; c < kCameras; ++c) {
      writer.Append(c, f, CaptureNs(f), testing_rec::SendNs(f, c), Shelf().frames[f][c]);
      if (HasPartsSample(f, c)) writer.AppendPartObservations(c, f, CaptureNs(f), PartsSendNs(f, c), ExpectedParts(f, c));
    }
    writer.Append(f, CaptureNs(f), CaptureNs(f) + 9'000'000, testing_rec::TestPeople(f));
  }
  writer.AppendPartObservations(1, 0, CaptureNs(0), 77, TestParts(3, 1));
  writer.Close();
}

using testing_rec::IoErrorOf;

/// Checks everything a reader of the 4-frame WriteMixed file returns.
void ExpectMixed(const RecordingReader& reader, const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<RecordedSampleInfo> samples = reader.Samples();
  ASSERT_EQ(samples.size(), 4u * kCameras + 19u + 4u + 1u);
  std::size_t parts_seen = 0;
  for (const RecordedSampleInfo& s : samples) {
    if (s.kind != RecordedSampleKind::kPartObservations) continue;
    ++parts_seen;
    if (s.send_time_ns == 77) continue;  // the repeat
    EXPECT_EQ(s.capture_time_ns, CaptureNs(s.frame_id));
    EXPECT_EQ(s.send_time_ns, PartsSendNs(s.frame_id, s.camera_index));
  }
  EXPECT_EQ(parts_seen, 20u);
  EXPECT_EQ(samples.back().kind, RecordedSampleKind::kPartObservations);

  // The body detections and skeletons in between are untouched.
  const std::vector<FrameDetections> detections = reader.DetectionsByFrame();
  ASSERT_EQ(detections.size(), 4u);
  for (int f = 0; f < 4; ++f)
    for (int c = 0; c < kCameras; ++c) ExpectSameView(detections[f][c], Shelf().frames[f][c], "detections");
  const std::vector<RecordedSkeletons> skeletons = reader.Skeletons();
  ASSERT_EQ(skeletons.size(), 4u);
  for (int f = 0; f < 4; ++f) ExpectSamePeople(skeletons[f].people, testing_rec::TestPeople(f), "skeletons");

  EXPECT_EQ(reader.PartFrameIds(), (std::vector<std::int64_t>{0, 1, 2, 3}));
  const std::vector<FrameParts> frames = reader.PartsByFrame();
  ASSERT_EQ(frames.size(), 4u);
  for (int f = 0; f < 4; ++f) {
    ASSERT_EQ(frames[f].size(), static_cast<std::size_t>(kCameras));
    for (int c = 0; c < kCameras; ++c) {
      const std::string at = "frame " + std::to_string(f) + " camera " + std::to_string(c);
      ExpectSameParts(frames[f][c], ExpectedParts(f, c), at);  // frame 0 camera 1: the first sample stands
      ExpectSameParts(reader.PartsOfFrame(f)[c], ExpectedParts(f, c), at + " (random access)");
    }
  }
  const FrameParts never = reader.PartsOfFrame(99);
  ASSERT_EQ(never.size(), static_cast<std::size_t>(kCameras));
  for (const auto& view : never) EXPECT_TRUE(view.empty());

  const std::vector<RecordedPartObservations> all = reader.PartObservations();  // arrival order, repeats too
  ASSERT_EQ(all.size(), 20u);
  EXPECT_EQ(all[0].frame_id, 0);
  EXPECT_EQ(all[0].camera_index, 0);
  EXPECT_EQ(all[0].capture_time_ns, CaptureNs(0));
  EXPECT_EQ(all[0].send_time_ns, PartsSendNs(0, 0));
  EXPECT_EQ(all.back().camera_index, 1);
  EXPECT_EQ(all.back().send_time_ns, 77);
  ExpectSameParts(all.back().parts, TestParts(3, 1), "the repeated sample");
}

TEST(PartObservationsRecording, RoundTripMixedWithBodyDetectionsIsBitExact) {
  ScratchDir dir;
  const std::string path = dir.Path("mixed.tcaprec"), scanned = dir.Path("scanned.tcaprec");
  WriteMixed(path, 4);
  const RecordingReader reader(path);
  EXPECT_TRUE(reader.used_index());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_EQ(reader.sample_count(), 44u);
  ExpectMixed(reader, "indexed");
  // The frame with the special values really holds them.
  EXPECT_EQ(Bits(reader.PartsOfFrame(1)[2][0].keypoints(0, 0)), Bits(-0.0));
  EXPECT_EQ(reader.PartsOfFrame(1)[2][2].person_id, -1);

  // Without its footer the file is scanned, with the same result.
  const std::string bytes = testing_rec::ReadBytes(path);
  testing_rec::WriteBytes(scanned, bytes.substr(0, bytes.size() - kRecordingFooterBytes));
  const RecordingReader scan(scanned);
  EXPECT_FALSE(scan.used_index());
  ExpectMixed(scan, "scanned");
}

TEST(PartObservationsRecording, RecordingWithoutPartsStillReads) {
  ScratchDir dir;
  const std::string path = dir.Path("old.tcaprec");
  testing_rec::WriteShelf(path, 3);  // detections and skeletons only, as before parts existed
  // The file holds only the record types and index fields of the layout before parts.
  const std::string bytes = testing_rec::ReadBytes(path);
  google::protobuf::io::ArrayInputStream in(bytes.data() + kRecordingMagic.size(),
                                            static_cast<int>(bytes.size() - kRecordingMagic.size() - kRecordingFooterBytes));
  int records = 0;
  for (recording::Record r; google::protobuf::util::ParseDelimitedFromZeroCopyStream(&r, &in, nullptr); r.Clear()) {
    ++records;
    EXPECT_FALSE(r.has_part_observations());
    if (r.has_index()) {
      for (const recording::FrameIndex& f : r.index().frames()) EXPECT_EQ(f.part_offsets_size(), 0);
    }
  }
  EXPECT_EQ(records, 1 + 3 * 6 + 1);

  for (const bool closed : {true, false}) {
    if (!closed) testing_rec::WriteBytes(path, bytes.substr(0, bytes.size() - kRecordingFooterBytes));
    const RecordingReader reader(path);
    EXPECT_EQ(reader.used_index(), closed);
    EXPECT_EQ(reader.sample_count(), 18u);
    EXPECT_TRUE(reader.PartFrameIds().empty());
    EXPECT_TRUE(reader.PartsByFrame().empty());
    EXPECT_TRUE(reader.PartObservations().empty());
    const FrameParts frame = reader.PartsOfFrame(0);
    ASSERT_EQ(frame.size(), static_cast<std::size_t>(kCameras));
    for (const auto& view : frame) EXPECT_TRUE(view.empty());
    EXPECT_EQ(reader.DetectionsByFrame().size(), 3u);
    for (const RecordedSampleInfo& s : reader.Samples()) EXPECT_NE(s.kind, RecordedSampleKind::kPartObservations);
  }
}

TEST(PartObservationsRecording, EveryCutKeepsTheWholePartSamplesBeforeIt) {
  ScratchDir dir;
  const std::string full = dir.Path("full.tcaprec"), cut = dir.Path("cut.tcaprec");
  WriteMixed(full, 2);
  const std::string bytes = testing_rec::ReadBytes(full);
  const RecordingReader whole_file(full);
  const std::vector<RecordedSampleInfo> samples = whole_file.Samples();
  const std::vector<RecordedPartObservations> parts = whole_file.PartObservations();
  ASSERT_EQ(parts.size(), 11u);

  std::set<std::size_t> cuts;
  for (std::size_t s = samples.front().byte_offset; s < bytes.size(); s += 499) cuts.insert(s);
  for (const RecordedSampleInfo& s : samples) {
    if (s.kind != RecordedSampleKind::kPartObservations) continue;
    for (std::size_t d : {0, 1, 2, 40}) cuts.insert(s.byte_offset + d);
    cuts.insert(s.byte_offset + s.byte_size - 1);
  }
  for (std::size_t size : cuts) {
    const std::string what = "cut at byte " + std::to_string(size) + " of " + std::to_string(bytes.size());
    testing_rec::WriteBytes(cut, bytes.substr(0, size));
    std::size_t whole = 0, whole_parts = 0;
    for (; whole < samples.size() && samples[whole].byte_offset + samples[whole].byte_size <= size; ++whole)
      whole_parts += samples[whole].kind == RecordedSampleKind::kPartObservations;
    try {
      const RecordingReader reader(cut);
      ASSERT_EQ(reader.warnings().size(), 1u) << what;
      EXPECT_THAT(reader.warnings()[0], AllOf(HasSubstr(cut), HasSubstr(std::to_string(whole) + " whole sample")))
          << what;
      ASSERT_EQ(reader.sample_count(), whole) << what;
      const std::vector<RecordedPartObservations> got = reader.PartObservations();
      ASSERT_EQ(got.size(), whole_parts) << what;
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].frame_id, parts[i].frame_id) << what;
        EXPECT_EQ(got[i].camera_index, parts[i].camera_index) << what;
        ExpectSameParts(got[i].parts, parts[i].parts, what);
      }
      EXPECT_NO_THROW(reader.PartsByFrame()) << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << " threw: " << e.what();
    }
  }
}

TEST(PartObservationsRecording, MisshapenPartSamplesNameOffsetAndField) {
  ScratchDir dir;
  const std::string bad = dir.Path("bad.tcaprec");
  // Header, then frame 0: camera 0's detections and parts, then frame 1 likewise.
  std::vector<recording::Record> good(1);
  for (const Camera& c : Shelf().cameras) CameraToProto(c, good[0].mutable_header()->mutable_calibration()->add_cameras());
  good[0].mutable_header()->set_format_version(kRecordingFormatVersion);
  good[0].mutable_header()->set_layout_name("BODY25");
  LayoutToProto(Body25Layout(), good[0].mutable_header()->mutable_layout());
  for (int f = 0; f < 2; ++f) {
    recording::Record det, parts;
    recording::BodyDetections* d = det.mutable_body_detections();
    d->set_camera_name(Shelf().cameras[0].name()), d->set_frame_id(f), d->set_layout_name("BODY25");
    ViewDetectionsToProto(Shelf().frames[f][0], d);
    recording::PartObservations* p = parts.mutable_part_observations();
    p->set_camera_name(Shelf().cameras[0].name()), p->set_frame_id(f);
    for (const PartObservation& part : TestParts(f, 0)) PartObservationToProto(part, p->add_parts());
    good.push_back(det), good.push_back(parts);
  }
  const std::vector<std::pair<std::function<void(recording::PartObservations*)>, std::string>> cases = {
      {[](auto* p) { p->set_camera_name("7"); }, "camera name '7'"},
      {[](auto* p) { p->set_camera_index(9); }, "outside the rig"},
      {[](auto* p) { p->mutable_parts(1)->mutable_keypoints()->RemoveLast(); },
       "part 1: right_hand keypoints: 20 keypoints, expected 21"},
      {[](auto* p) { p->mutable_parts(2)->add_keypoints(); }, "part 2: face keypoints: 69 keypoints, expected 68"},
      {[](auto* p) { p->mutable_parts(0)->mutable_regressed_pose()->RemoveLast(); },
       "part 0: left_hand regressed_pose: 44 values"},
      {[](auto* p) { p->mutable_parts(0)->add_regressed_orientation(1.0); },
       "part 0: left_hand regressed_orientation: 4 values"},
      {[](auto* p) { p->mutable_parts(2)->set_part(static_cast<recording::PartKind>(7)); }, "part 2: part: kind 7"},
  };
  for (const auto& [mutate, expected] : cases) {
    std::vector<recording::Record> records = good;
    mutate(records[4].mutable_part_observations());  // frame 1's parts
    std::vector<std::uint64_t> offsets;
    const std::string forged = Forge(records, &offsets);
    const std::string at = "byte " + std::to_string(offsets[3]);
    for (const bool keep_footer : {true, false}) {
      testing_rec::WriteBytes(bad, keep_footer ? forged : forged.substr(0, forged.size() - kRecordingFooterBytes));
      const RecordingReader reader(bad);
      EXPECT_EQ(reader.used_index(), keep_footer) << expected;
      EXPECT_THAT(IoErrorOf([&] { reader.PartsByFrame(); }), AllOf(HasSubstr(bad), HasSubstr(at), HasSubstr(expected)));
      EXPECT_THAT(IoErrorOf([&] { reader.PartObservations(); }), AllOf(HasSubstr(at), HasSubstr(expected)));
      EXPECT_THAT(IoErrorOf([&] { reader.PartsOfFrame(1); }), AllOf(HasSubstr(at), HasSubstr(expected)));
      EXPECT_NO_THROW(reader.PartsOfFrame(0)) << expected;
      EXPECT_NO_THROW(reader.DetectionsByFrame()) << expected;
    }
  }
  // Untampered, the forged file reads.
  std::vector<std::uint64_t> offsets;
  testing_rec::WriteBytes(bad, Forge(good, &offsets));
  ExpectSameParts(RecordingReader(bad).PartsOfFrame(1)[0], TestParts(1, 0), "forged");
}

TEST(PartObservationsRecording, CorruptPartRecordsNameTheOffset) {
  ScratchDir dir;
  const std::string good = dir.Path("good.tcaprec"), bad = dir.Path("bad.tcaprec");
  WriteMixed(good, 2);
  const std::string bytes = testing_rec::ReadBytes(good);
  std::vector<RecordedSampleInfo> parts;
  for (const RecordedSampleInfo& s : RecordingReader(good).Samples())
    if (s.kind == RecordedSampleKind::kPartObservations) parts.push_back(s);
  const RecordedSampleInfo& s = parts[4];  // in the middle of the file
  const std::string at = "byte " + std::to_string(s.byte_offset);
  auto patched = [&](std::uint64_t offset, const std::string& patch, bool keep_footer) {
    std::string b = bytes;
    b.replace(offset, patch.size(), patch);
    if (!keep_footer) b.resize(b.size() - kRecordingFooterBytes);
    testing_rec::WriteBytes(bad, b);
  };
  const unsigned char first = static_cast<unsigned char>(bytes[s.byte_offset]);
  ASSERT_TRUE(first & 0x80) << "expected a multi-byte varint";
  ASSERT_TRUE((first & 0x7f) > 0 && (first & 0x7f) < 0x7f) << "the low byte must take +-1 without a carry";
  for (int delta : {-1, +1}) {  // a byte count off by one
    const std::string patch(1, static_cast<char>(((first & 0x7f) + delta) | 0x80));
    patched(s.byte_offset, patch, true);
    const RecordingReader indexed(bad);
    EXPECT_TRUE(indexed.used_index());
    EXPECT_THAT(IoErrorOf([&] { indexed.PartsByFrame(); }), AllOf(HasSubstr(bad), HasSubstr(at)));
    EXPECT_THAT(IoErrorOf([&] { indexed.Samples(); }), HasSubstr(at));
    patched(s.byte_offset, patch, false);
    EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad); }), AllOf(HasSubstr(bad), HasSubstr(at)));
  }
  // Garbage where the Record's field tag should be.
  const std::size_t prefix = (bytes[s.byte_offset + 1] & 0x80) ? 3 : 2;
  patched(s.byte_offset + prefix, "\xff", false);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad); }), AllOf(HasSubstr(at), HasSubstr("parse")));
  patched(s.byte_offset + prefix, "\xff", true);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader(bad).PartsByFrame(); }), HasSubstr(at));
}

TEST(PartObservationsRecording, WriterRejectsBadPartsWithoutWritingThem) {
  ScratchDir dir;
  const std::string path = dir.Path("bad.tcaprec");
  RecordingWriter writer(path, Shelf().cameras, Body25Layout(), {false});
  const std::vector<PartObservation> good = TestParts(0, 2);
  EXPECT_THROW(writer.AppendPartObservations(5, 0, 0, 0, good), std::invalid_argument);
  EXPECT_THROW(writer.AppendPartObservations(-1, 0, 0, 0, good), std::invalid_argument);
  const std::vector<std::pair<std::function<void(PartObservation*)>, std::string>> cases = {
      {[](auto* p) { p->view = 3; }, "part 1 of camera 2: view 3"},
      {[](auto* p) { p->keypoints.conservativeResize(3, 20); }, "part 1 of camera 2: right_hand keypoints: 20"},
      {[](auto* p) { p->regressed_pose = Eigen::VectorXd::Zero(44); }, "regressed_pose: 44 values"},
      {[](auto* p) { p->part = static_cast<BodyPart>(9); }, "part kind 9"},
  };
  for (const auto& [mutate, expected] : cases) {
    std::vector<PartObservation> parts = good;
    mutate(&parts[1]);
    try {
      writer.AppendPartObservations(2, 0, 0, 0, parts);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr(expected)));
    }
  }
  EXPECT_EQ(writer.sample_count(), 0u);
  writer.AppendPartObservations(2, 0, 0, 0, good);
  writer.Close();
  EXPECT_THROW(writer.AppendPartObservations(2, 0, 0, 0, good), std::logic_error);
  const RecordingReader reader(path);
  EXPECT_EQ(reader.sample_count(), 1u);
  EXPECT_TRUE(reader.warnings().empty());
  ExpectSameParts(reader.PartsOfFrame(0)[2], good, "the one good sample");
}

}  // namespace
}  // namespace tcap
