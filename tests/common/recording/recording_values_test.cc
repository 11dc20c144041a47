// Hostile values in recordings (issue 18): a built-in layout name on other joints, frame ids
// outside 0..kMaxFrameId, non-finite or negative numbers, a huge byte count in the
// middle of the file. Each ends in an IoError naming the file and the record's offset.
#include <cmath>
#include <functional>
#include <limits>

#include "common/io/io_error.h"
#include "tests/common/recording/recording_test_util.h"
#include "tests/support/error_message.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing_rec::Forge;
using testing_rec::RecordsOf;
using testing_rec::ScratchDir;

using testing_rec::IoErrorOf;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class RecordingValues : public ::testing::Test {
 protected:
  void SetUp() override {
    testing_rec::WriteShelf(good_, 3);
    records_ = RecordsOf(testing_rec::ReadBytes(good_));
    records_.pop_back();  // Forge writes its own index
    ASSERT_TRUE(records_[1].has_body_detections());
  }
  /// Forges the recording with `mutate` applied to record `i` and returns the error of
  /// reading every sample, with the index (`closed`) or by scanning.
  std::string ErrorWith(std::size_t i, const std::function<void(recording::Record*)>& mutate, bool closed,
                        std::uint64_t* offset = nullptr) {
    std::vector<recording::Record> records = records_;
    mutate(&records[i]);
    std::vector<std::uint64_t> offsets;
    std::string bytes = Forge(records, &offsets);
    if (!closed) bytes.resize(bytes.size() - kRecordingFooterBytes);
    testing_rec::WriteBytes(bad_, bytes);
    if (offset) *offset = offsets[i - 1];
    return IoErrorOf([&] {
      const RecordingReader reader(bad_);
      reader.DetectionsByFrame();
      reader.Skeletons();
    });
  }

  ScratchDir dir_;
  const std::string good_ = dir_.Path("good.tcaprec"), bad_ = dir_.Path("bad.tcaprec");
  std::vector<recording::Record> records_;
};

// Issue 18: a header saying BODY25 over a 2-joint layout aborted the replay downstream.
TEST_F(RecordingValues, BuiltInLayoutNameOnOtherJointsIsRefused) {
  const auto two_joints = [](recording::Record* r) {
    recording::Layout* layout = r->mutable_header()->mutable_layout();
    layout->mutable_joint_names()->DeleteSubrange(2, layout->joint_names_size() - 2);
    layout->clear_parents();
    layout->add_parents(-1);
    layout->add_parents(0);
    layout->clear_limbs();
    recording::Limb* limb = layout->add_limbs();
    limb->set_a(0);
    limb->set_b(1);
    layout->set_root(0);
  };
  for (bool closed : {true, false}) {
    EXPECT_THAT(ErrorWith(0, two_joints, closed),
                AllOf(HasSubstr(bad_), HasSubstr("layout 'BODY25' has 2 joints and 1 limbs"), HasSubstr("25 and 26")));
  }
}

// Issue 18: frame ids -1 and 2^31 aborted readers; 2^32 was written as frame 0.
TEST_F(RecordingValues, FrameIdsOutsideTheRangeAreRefusedNamingTheOffset) {
  for (const std::int64_t id : {std::int64_t{-1}, std::int64_t{1} << 31, std::int64_t{1} << 32}) {
    for (bool closed : {true, false}) {
      std::uint64_t offset = 0;
      const std::string error = ErrorWith(4, [&](recording::Record* r) { r->mutable_body_detections()->set_frame_id(id); },
                                          closed, &offset);
      EXPECT_THAT(error, AllOf(HasSubstr(bad_), HasSubstr("byte " + std::to_string(offset)),
                               HasSubstr("frame id " + std::to_string(id) + " is outside 0..2147483647")))
          << id;
    }
  }
  const testing_rec::ShelfData& shelf = testing_rec::Shelf();
  RecordingWriter writer(dir_.Path("w.tcaprec"), shelf.cameras, Body25Layout());
  writer.Append(0, 0, 1, 2, shelf.frames[0][0]);
  for (const std::int64_t id : {std::int64_t{-1}, std::int64_t{1} << 31, std::int64_t{1} << 32}) {
    EXPECT_THROW(writer.Append(0, id, 1, 2, shelf.frames[1][0]), std::invalid_argument) << id;
    EXPECT_THROW(writer.Append(id, 1, 2, {}), std::invalid_argument) << id;
    EXPECT_THROW(writer.AppendPartObservations(0, id, 1, 2, {}), std::invalid_argument) << id;
  }
  writer.Close();
  const RecordingReader reader(dir_.Path("w.tcaprec"));
  ASSERT_EQ(reader.sample_count(), 1u);  // frame 0 is not overwritten
  testing_rec::ExpectSameView(reader.DetectionsOfFrame(0)[0], shelf.frames[0][0], "frame 0");
}

// Issue 18: NaN/inf coordinates and NaN or negative scores and PAFs were accepted (the text
// reader rejects them).
TEST_F(RecordingValues, NonFiniteOrNegativeNumbersAreRefused) {
  // Sample 4 is frame 0's camera 3; find a joint with a candidate and a PAF with entries.
  const recording::BodyDetections& d = records_[4].body_detections();
  int joint = 0, paf = 0;
  while (d.joints(joint).candidates_size() == 0) ++joint;
  while (d.pafs(paf).values_size() == 0) ++paf;
  using Mutation = std::function<void(recording::BodyDetections*)>;
  const std::vector<std::pair<Mutation, std::string>> cases = {
      {[&](auto* s) { s->mutable_joints(joint)->mutable_candidates(0)->set_x(kNaN); }, "not finite"},
      {[&](auto* s) { s->mutable_joints(joint)->mutable_candidates(0)->set_y(kInf); }, "not finite"},
      {[&](auto* s) { s->mutable_joints(joint)->mutable_candidates(0)->set_score(kNaN); }, "score nan, outside [0, 10]"},
      {[&](auto* s) { s->mutable_joints(joint)->mutable_candidates(0)->set_score(-0.5); }, "score -0.5"},
      {[&](auto* s) { s->mutable_pafs(paf)->set_values(0, kNaN); }, "is nan, outside [0, 10]"},
      {[&](auto* s) { s->mutable_pafs(paf)->set_values(0, -1); }, "is -1, outside [0, 10]"},
  };
  for (const auto& [mutate, expected] : cases) {
    std::uint64_t offset = 0;
    const std::string error = ErrorWith(4, [&](recording::Record* r) { mutate(r->mutable_body_detections()); }, true, &offset);
    EXPECT_THAT(error, AllOf(HasSubstr("byte " + std::to_string(offset)), HasSubstr(expected)));
  }
}

// Issue 18: a 64 MiB byte count in the middle of a recording only warned (taken for a cut).
TEST_F(RecordingValues, HugeSampleLengthInTheMiddleIsAnErrorNamingTheOffset) {
  const std::string bytes = testing_rec::ReadBytes(good_);
  const std::vector<RecordedSampleInfo> samples = RecordingReader(good_).Samples();
  const std::uint64_t at = samples[7].byte_offset;
  std::size_t prefix = 1;
  while (static_cast<unsigned char>(bytes[at + prefix - 1]) & 0x80) ++prefix;
  const std::string varint_64mib = "\x80\x80\x80\x20";
  const std::string bad = bytes.substr(0, at) + varint_64mib + bytes.substr(at + prefix, bytes.size() - at - prefix - kRecordingFooterBytes);
  testing_rec::WriteBytes(bad_, bad);
  EXPECT_THAT(IoErrorOf([&] { RecordingReader r(bad_); }),
              AllOf(HasSubstr(bad_), HasSubstr("record at byte " + std::to_string(at)), HasSubstr("16 MiB limit of a sample")));
  // The same cut as the last record is a truncation, as before: kept samples and a warning.
  testing_rec::WriteBytes(bad_, bytes.substr(0, at) + varint_64mib);
  const RecordingReader cut(bad_);
  EXPECT_EQ(cut.sample_count(), 7u);
  ASSERT_EQ(cut.warnings().size(), 1u);
  EXPECT_THAT(cut.warnings()[0], HasSubstr("truncated"));
}

}  // namespace
}  // namespace tcap
