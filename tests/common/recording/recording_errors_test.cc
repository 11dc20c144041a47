#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <functional>
#include <map>

#include "common/io/io_error.h"
#include "common/recording/recording_format.h"
#include "tests/support/error_message.h"
#include "tests/common/recording/recording_test_util.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing_rec::Forge;
using testing_rec::RecordsOf;
using testing_rec::ScratchDir;
using testing_rec::Shelf;

using testing_rec::IoErrorOf;

class RecordingErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    testing_rec::WriteShelf(good_, 4);
    bytes_ = testing_rec::ReadBytes(good_);
    samples_ = RecordingReader(good_).Samples();
    ASSERT_EQ(samples_.size(), 24u);
  }
  /// Writes the good recording with `bytes` put at `offset`, optionally without its footer.
  std::string Patched(std::uint64_t offset, const std::string& bytes, bool keep_footer = true) {
    std::string b = bytes_;
    b.replace(offset, bytes.size(), bytes);
    if (!keep_footer) b.resize(b.size() - kRecordingFooterBytes);
    testing_rec::WriteBytes(bad_, b);
    return bad_;
  }

  ScratchDir dir_;
  const std::string good_ = dir_.Path("good.tcaprec"), bad_ = dir_.Path("bad.tcaprec");
  std::string bytes_;
  std::vector<RecordedSampleInfo> samples_;
};

TEST_F(RecordingErrors, MissingFileNamesTheFile) {
  const std::string missing = dir_.Path("nowhere.tcaprec");
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(missing); }), AllOf(HasSubstr(missing), HasSubstr("cannot open")));
}

TEST_F(RecordingErrors, BadMagicNamesTheFileAndTheBytes) {
  testing_rec::WriteBytes(bad_, "PK\x03\x04 this is a zip file, not a recording");
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), AllOf(HasSubstr(bad_), HasSubstr("not a tcap recording"),
                                                                 HasSubstr("PK\\x03\\x04"), HasSubstr("TCAPREC1")));
  testing_rec::WriteBytes(bad_, "TCAPRE");  // a cut magic is a cut, whatever the reason
  EXPECT_EQ(RecordingReader(bad_).warnings().size(), 1u);
  testing_rec::WriteBytes(bad_, "TCAPXX");
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), HasSubstr("not a tcap recording"));
  Patched(0, "TCAPREC2");
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
              AllOf(HasSubstr(bad_), HasSubstr("\"TCAPREC2\""), HasSubstr("newer")));
}

TEST_F(RecordingErrors, FutureFormatVersionIsRefused) {
  recording::Record record;
  recording::Header* header = record.mutable_header();
  header->set_format_version(kRecordingFormatVersion + 1);
  header->set_tcap_version("9.0.0");
  LayoutToProto(Body25Layout(), header->mutable_layout());
  header->set_layout_name("BODY25");
  CameraToProto(Shelf().cameras[0], header->mutable_calibration()->add_cameras());
  std::string bytes(kRecordingMagic);
  google::protobuf::io::StringOutputStream out(&bytes);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToZeroCopyStream(record, &out));
  testing_rec::WriteBytes(bad_, bytes);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
              AllOf(HasSubstr(bad_), HasSubstr("format version 2"), HasSubstr("9.0.0"), HasSubstr("newer tcap")));
  // Only the version was wrong: the same header with version 1 reads.
  header->set_format_version(kRecordingFormatVersion);
  bytes = std::string(kRecordingMagic);
  google::protobuf::io::StringOutputStream out1(&bytes);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToZeroCopyStream(record, &out1));
  testing_rec::WriteBytes(bad_, bytes);
  EXPECT_TRUE(RecordingReader(bad_).has_header());
}

// The byte count of a sample in the middle, off by one either way, in a closed file (read
// through the index) and in one without footer (scanned): an IoError naming the offset.
TEST_F(RecordingErrors, CorruptLengthInTheMiddleNamesTheOffset) {
  const RecordedSampleInfo& s = samples_[9];
  ASSERT_EQ(s.kind, RecordedSampleKind::kBodyDetections);
  const std::string at = "byte " + std::to_string(s.byte_offset);
  const unsigned char first = static_cast<unsigned char>(bytes_[s.byte_offset]);
  ASSERT_TRUE(first & 0x80) << "expected a multi-byte varint";
  for (int delta : {-1, +1}) {
    const std::string patch(1, static_cast<char>(((first & 0x7f) + delta) | 0x80));
    Patched(s.byte_offset, patch, true);
    const RecordingReader indexed(bad_);
    EXPECT_TRUE(indexed.used_index());
    EXPECT_THAT(IoErrorOf([&] { indexed.DetectionsByFrame(); }), AllOf(HasSubstr(bad_), HasSubstr(at)));
    EXPECT_THAT(IoErrorOf([&] { indexed.Samples(); }), HasSubstr(at));
    Patched(s.byte_offset, patch, false);
    EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), AllOf(HasSubstr(bad_), HasSubstr(at)));
  }
  // A huge count: no record is that big, so even without an index it is not taken for a cut.
  Patched(s.byte_offset, "\xff\xff\xff\xff\x0f", false);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), AllOf(HasSubstr(at), HasSubstr("limit")));
  // A count running past the end of a closed file contradicts the index.
  Patched(s.byte_offset, "\xff\xff\x0f", true);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader(bad_).DetectionsByFrame(); }), HasSubstr(at));
}

// A byte count that swallows the next record whole, in a scanned and an indexed file.
TEST_F(RecordingErrors, LengthSwallowingTheNextRecordIsCaught) {
  for (std::size_t i = 3; i < 17; ++i) {
    const RecordedSampleInfo& s = samples_[i];
    const std::uint64_t length = s.byte_size - 2 + samples_[i + 1].byte_size;
    ASSERT_LT(length, 1u << 14) << "the test assumes two-byte varints";
    const std::string varint{static_cast<char>((length & 0x7f) | 0x80), static_cast<char>(length >> 7)};
    const std::string at = "byte " + std::to_string(s.byte_offset);
    Patched(s.byte_offset, varint, false);
    EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), AllOf(HasSubstr(bad_), HasSubstr(at))) << "sample " << i;
    Patched(s.byte_offset, varint, true);
    EXPECT_THAT(IoErrorOf([&] { RecordingReader(bad_).Samples(); }), HasSubstr(at)) << "sample " << i;
  }
}

// A record that parses but carries fields a v1 Record does not have: a record type of a
// newer format, or the neighbour's bytes taken in by a misframing. Both are refused.
TEST_F(RecordingErrors, RecordWithUnknownFieldsIsRefused) {
  const std::uint64_t at = samples_[2].byte_offset;
  recording::Record sample;
  ASSERT_TRUE(sample.ParseFromString(bytes_.substr(at + 2, samples_[2].byte_size - 2)));
  for (const std::string& payload : {sample.SerializeAsString() + "\x28\x01", std::string("\x2a\x00", 2)}) {
    std::string b = bytes_.substr(0, at);
    google::protobuf::io::StringOutputStream out(&b);
    google::protobuf::io::CodedOutputStream coded(&out);
    coded.WriteVarint32(static_cast<std::uint32_t>(payload.size()));
    coded.WriteString(payload);
    coded.Trim();
    testing_rec::WriteBytes(bad_, b + bytes_.substr(samples_[3].byte_offset));
    EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
                AllOf(HasSubstr("byte " + std::to_string(at)), HasSubstr("no single known record")));
  }
}

// An index that leaves a sample out: the record before the gap does not end where the
// index says the next one starts.
TEST_F(RecordingErrors, IndexThatSkipsASampleIsCaught) {
  const std::uint64_t index_at = samples_.back().byte_offset + samples_.back().byte_size;
  recording::Record record;
  google::protobuf::io::ArrayInputStream in(bytes_.data() + index_at, static_cast<int>(bytes_.size() - index_at));
  ASSERT_TRUE(google::protobuf::util::ParseDelimitedFromZeroCopyStream(&record, &in, nullptr));
  ASSERT_TRUE(record.has_index());
  recording::FrameIndex* frame1 = record.mutable_index()->mutable_frames(1);
  ASSERT_EQ(frame1->detection_offsets(2), samples_[8].byte_offset);
  frame1->mutable_detection_offsets()->erase(frame1->mutable_detection_offsets()->begin() + 2);
  record.mutable_index()->set_sample_count(samples_.size() - 1);
  std::string b = bytes_.substr(0, index_at);
  google::protobuf::io::StringOutputStream out(&b);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToZeroCopyStream(record, &out));
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((index_at >> (8 * i)) & 0xff));
  b += kRecordingFooterMagic;
  testing_rec::WriteBytes(bad_, b);
  const RecordingReader reader(bad_);
  ASSERT_TRUE(reader.used_index());
  EXPECT_THAT(
      IoErrorOf([&] { reader.DetectionsByFrame(); }),
      AllOf(HasSubstr("byte " + std::to_string(samples_[7].byte_offset)), HasSubstr("corrupt length or index")));
}

// Trailing zeros excuse only the record that runs into them, not damage further up.
TEST_F(RecordingErrors, ZeroTailDoesNotHideCorruptionBeforeIt) {
  const RecordedSampleInfo& s = samples_[9];
  std::string b = bytes_.substr(0, bytes_.size() - kRecordingFooterBytes) + std::string(64, '\0');
  b[s.byte_offset + 2] = '\xff';
  testing_rec::WriteBytes(bad_, b);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), HasSubstr("byte " + std::to_string(s.byte_offset)));
}

TEST_F(RecordingErrors, CorruptDataInTheMiddleNamesTheOffset) {
  const RecordedSampleInfo& s = samples_[7];
  const std::size_t prefix = 2;  // the record's varint byte count
  ASSERT_TRUE((bytes_[s.byte_offset] & 0x80) && !(bytes_[s.byte_offset + 1] & 0x80));
  Patched(s.byte_offset + prefix, "\xff", false);  // the Record's field tag
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
              AllOf(HasSubstr(bad_), HasSubstr("byte " + std::to_string(s.byte_offset)), HasSubstr("parse")));
  Patched(s.byte_offset + prefix, "\xff", true);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader(bad_).DetectionsByFrame(); }),
              AllOf(HasSubstr(bad_), HasSubstr("byte " + std::to_string(s.byte_offset))));
}

TEST_F(RecordingErrors, DamagedFooterFallsBackToScanning) {
  // The footer names a byte that is not the index: warn, scan, lose nothing.
  Patched(bytes_.size() - kRecordingFooterBytes, std::string("\x09\0\0\0\0\0\0\0", 8));
  const RecordingReader reader(bad_);
  EXPECT_FALSE(reader.used_index());
  ASSERT_EQ(reader.warnings().size(), 1u);
  EXPECT_THAT(reader.warnings()[0], HasSubstr("index is unusable"));
  EXPECT_EQ(reader.sample_count(), samples_.size());
  // Bytes after the index that are not its footer are damage.
  testing_rec::WriteBytes(bad_, bytes_ + "x");
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }), AllOf(HasSubstr(bad_), HasSubstr("not its footer")));
}

TEST_F(RecordingErrors, SampleNotMatchingTheHeaderNamesTheOffset) {
  // A second header where a sample should be.
  const std::uint64_t header_bytes = samples_[0].byte_offset - kRecordingMagic.size();
  const std::string header = bytes_.substr(kRecordingMagic.size(), header_bytes);
  std::string b = bytes_.substr(0, samples_[3].byte_offset) + header;
  testing_rec::WriteBytes(bad_, b);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
              AllOf(HasSubstr("byte " + std::to_string(samples_[3].byte_offset)), HasSubstr("second header")));
}

// A sample that frames and parses but contradicts the header: IoError naming the record's
// offset and the field, whether the file is read through its index or scanned.
TEST_F(RecordingErrors, SampleContradictingTheHeaderNamesOffsetAndField) {
  const std::vector<recording::Record> good = RecordsOf(bytes_);
  ASSERT_EQ(good.size(), 1 + samples_.size() + 1);
  const std::vector<std::pair<std::function<void(recording::BodyDetections*)>, std::string>> cases = {
      {[](auto* d) { d->set_camera_name("7"); }, "camera name '7'"},
      {[](auto* d) { d->set_camera_index(9); }, "outside the rig"},
      {[](auto* d) { d->set_layout_name("COCO17"); }, "layout 'COCO17'"},
      {[](auto* d) { d->mutable_pafs()->RemoveLast(); }, "25 PAF matrices"},
      {[](auto* d) { d->mutable_joints()->RemoveLast(); }, "24 joints"},
      {[](auto* d) { d->mutable_pafs(0)->set_rows(d->pafs(0).rows() + 1); }, "PAF 0 (Neck-MidHip)"},
      {[](auto* d) { d->mutable_pafs(1)->add_values(0.5); }, "PAF 1"},
  };
  for (const auto& [mutate, expected] : cases) {
    std::vector<recording::Record> records(good.begin(), good.end() - 1);  // without the index
    mutate(records[9].mutable_body_detections());                          // sample 8
    std::vector<std::uint64_t> offsets;
    const std::string forged = Forge(records, &offsets);
    const std::string at = "byte " + std::to_string(offsets[8]);
    for (bool keep_footer : {true, false}) {
      testing_rec::WriteBytes(bad_, keep_footer ? forged : forged.substr(0, forged.size() - kRecordingFooterBytes));
      const RecordingReader reader(bad_);
      EXPECT_EQ(reader.used_index(), keep_footer);
      EXPECT_THAT(IoErrorOf([&] { reader.DetectionsByFrame(); }),
                  AllOf(HasSubstr(bad_), HasSubstr(at), HasSubstr(expected)));
      EXPECT_THAT(IoErrorOf([&] { reader.DetectionsOfFrame(1); }), AllOf(HasSubstr(at), HasSubstr(expected)));
      EXPECT_NO_THROW(reader.DetectionsOfFrame(0));
    }
  }
  // The untampered records forge a file that reads like the original.
  std::vector<std::uint64_t> offsets;
  testing_rec::WriteBytes(bad_, Forge({good.begin(), good.end() - 1}, &offsets));
  EXPECT_EQ(offsets.front(), samples_.front().byte_offset);
  EXPECT_EQ(RecordingReader(bad_).DetectionsByFrame().size(), 4u);
}

// An index whose frame id or kind differs from the record it points to.
TEST_F(RecordingErrors, IndexPromisingAnotherSampleNamesTheOffset) {
  const std::vector<recording::Record> good = RecordsOf(bytes_);
  std::vector<std::uint64_t> offsets;
  testing_rec::WriteBytes(bad_, Forge({good.begin(), good.end() - 1}, &offsets,
                                      [](recording::Index* index) { index->mutable_frames(2)->set_frame_id(77); }));
  const RecordingReader renamed(bad_);
  ASSERT_TRUE(renamed.used_index());
  EXPECT_THAT(IoErrorOf([&] { renamed.DetectionsByFrame(); }),
              AllOf(HasSubstr("byte " + std::to_string(offsets[12])), HasSubstr("promised")));
  offsets.clear();
  testing_rec::WriteBytes(bad_, Forge({good.begin(), good.end() - 1}, &offsets, [](recording::Index* index) {
                            recording::FrameIndex* f =
                                index->mutable_frames(0);  // swap a detections and a skeletons offset
                            const std::uint64_t detections = f->detection_offsets(4);
                            f->set_detection_offsets(4, f->skeleton_offsets(0));
                            f->set_skeleton_offsets(0, detections);
                          }));
  EXPECT_THAT(IoErrorOf([&] { RecordingReader(bad_).Samples(); }), HasSubstr("promised"));
}

}  // namespace
}  // namespace tcap
