#include <map>
#include <set>

#include "common/recording/recording_format.h"
#include "tests/common/recording/recording_test_util.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;
using testing_rec::ExpectSamePeople;
using testing_rec::ExpectSameView;
using testing_rec::ScratchDir;
using testing_rec::Shelf;

constexpr int kFrames = 6;  // 6 x (5 views + 1 skeletons) = 36 samples, about 120 kB

// What a reader must return for a file holding the first `whole` samples of WriteShelf:
// the frames that have detections, empty views where a camera's sample is missing.
void ExpectPrefix(const RecordingReader& reader, std::size_t whole, const std::string& what) {
  std::map<int, FrameDetections> expected;
  std::vector<int> skeleton_frames;
  for (std::size_t i = 0; i < whole; ++i) {
    const int f = static_cast<int>(i / 6), slot = static_cast<int>(i % 6);
    if (slot == 5) {
      skeleton_frames.push_back(f);
      continue;
    }
    auto [it, fresh] = expected.try_emplace(f, FrameDetections(5, ViewDetections::Empty(25, 26)));
    it->second[slot] = Shelf().frames[f][slot];
  }
  const std::vector<FrameDetections> frames = reader.DetectionsByFrame();
  ASSERT_EQ(frames.size(), expected.size()) << what;
  std::size_t n = 0;
  for (const auto& [f, views] : expected) {
    ASSERT_EQ(reader.DetectionFrameIds()[n], f) << what;
    for (int c = 0; c < 5; ++c) ExpectSameView(frames[n][c], views[c], what + ", frame " + std::to_string(f));
    ++n;
  }
  const std::vector<RecordedSkeletons> skeletons = reader.Skeletons();
  ASSERT_EQ(skeletons.size(), skeleton_frames.size()) << what;
  for (std::size_t i = 0; i < skeletons.size(); ++i) {
    EXPECT_EQ(skeletons[i].frame_id, skeleton_frames[i]) << what;
    ExpectSamePeople(skeletons[i].people, testing_rec::TestPeople(skeleton_frames[i]), what);
  }
}

class RecordingTruncation : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteShelf(full_, kFrames);
    bytes_ = testing_rec::ReadBytes(full_);
    const RecordingReader reader(full_);
    ASSERT_TRUE(reader.used_index());
    samples_ = reader.Samples();
    ASSERT_EQ(samples_.size(), kFrames * 6u);
  }
  static void WriteShelf(const std::string& path, int frames) { testing_rec::WriteShelf(path, frames); }

  /// Cuts the recording after `size` bytes and checks what a reader makes of it.
  void CheckCut(std::size_t size) {
    const std::string what = "cut at byte " + std::to_string(size) + " of " + std::to_string(bytes_.size());
    testing_rec::WriteBytes(cut_, bytes_.substr(0, size));
    std::size_t whole = 0;
    while (whole < samples_.size() && samples_[whole].byte_offset + samples_[whole].byte_size <= size) ++whole;
    try {
      const RecordingReader reader(cut_);
      EXPECT_FALSE(reader.used_index()) << what;
      ASSERT_EQ(reader.warnings().size(), 1u) << what;
      const std::string& warning = reader.warnings()[0];
      EXPECT_THAT(warning, HasSubstr(cut_)) << what;
      EXPECT_THAT(warning, HasSubstr("byte " + std::to_string(size))) << what;
      if (size < samples_.front().byte_offset) {  // the header itself is cut
        EXPECT_FALSE(reader.has_header()) << what;
        EXPECT_EQ(reader.sample_count(), 0u) << what;
        EXPECT_TRUE(reader.DetectionsByFrame().empty()) << what;
        return;
      }
      EXPECT_TRUE(reader.has_header()) << what;
      EXPECT_EQ(reader.cameras().size(), 5u) << what;
      EXPECT_THAT(warning, HasSubstr(std::to_string(whole) + " whole sample")) << what;
      ASSERT_EQ(reader.sample_count(), whole) << what;
      const std::vector<RecordedSampleInfo> got = reader.Samples();
      for (std::size_t i = 0; i < whole; ++i) {
        EXPECT_EQ(got[i].byte_offset, samples_[i].byte_offset) << what;
        EXPECT_EQ(got[i].camera_index, samples_[i].camera_index) << what;
        EXPECT_EQ(got[i].send_time_ns, samples_[i].send_time_ns) << what;
      }
      ExpectPrefix(reader, whole, what);
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << " threw: " << e.what();
    }
  }

  ScratchDir dir_;
  const std::string full_ = dir_.Path("full.tcaprec"), cut_ = dir_.Path("cut.tcaprec");
  std::string bytes_;
  std::vector<RecordedSampleInfo> samples_;
};

TEST_F(RecordingTruncation, EveryCutKeepsTheWholeSamplesBeforeIt) {
  std::set<std::size_t> cuts;
  for (std::size_t s = 0; s < bytes_.size(); s += 997) cuts.insert(s);
  for (std::size_t k = 1; k <= 20; ++k) cuts.insert(bytes_.size() - k);  // footer and index
  for (std::size_t s = 0; s <= 40; ++s) cuts.insert(s);                  // magic and header start
  for (const RecordedSampleInfo& s : samples_) {                         // at and around boundaries
    for (std::size_t d : {0, 1, 2}) cuts.insert(s.byte_offset + d);
    cuts.insert(s.byte_offset - 1);
  }
  for (std::size_t size : cuts) CheckCut(size);
}

TEST_F(RecordingTruncation, IndexAndScanGiveIdenticalResults) {
  const std::uint64_t index_at = samples_.back().byte_offset + samples_.back().byte_size;
  const std::string no_footer = dir_.Path("no_footer.tcaprec"), no_index = dir_.Path("no_index.tcaprec");
  testing_rec::WriteBytes(no_footer, bytes_.substr(0, bytes_.size() - kRecordingFooterBytes));
  testing_rec::WriteBytes(no_index, bytes_.substr(0, index_at));
  const RecordingReader indexed(full_), scanned(no_footer), unclosed(no_index);
  EXPECT_TRUE(indexed.used_index());
  EXPECT_FALSE(scanned.used_index());
  EXPECT_FALSE(unclosed.used_index());
  EXPECT_TRUE(indexed.warnings().empty());
  EXPECT_EQ(scanned.warnings().size(), 1u);
  EXPECT_EQ(unclosed.warnings().size(), 1u);
  for (const RecordingReader* other : {&scanned, &unclosed}) {
    const auto a = indexed.Samples(), b = other->Samples();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].kind, b[i].kind);
      EXPECT_EQ(a[i].frame_id, b[i].frame_id);
      EXPECT_EQ(a[i].camera_index, b[i].camera_index);
      EXPECT_EQ(a[i].capture_time_ns, b[i].capture_time_ns);
      EXPECT_EQ(a[i].send_time_ns, b[i].send_time_ns);
      EXPECT_EQ(a[i].byte_offset, b[i].byte_offset);
      EXPECT_EQ(a[i].byte_size, b[i].byte_size);
    }
    EXPECT_EQ(indexed.DetectionFrameIds(), other->DetectionFrameIds());
    const auto fa = indexed.DetectionsByFrame(), fb = other->DetectionsByFrame();
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t f = 0; f < fa.size(); ++f)
      for (int c = 0; c < 5; ++c) ExpectSameView(fa[f][c], fb[f][c], "frame " + std::to_string(f));
    const auto sa = indexed.Skeletons(), sb = other->Skeletons();
    ASSERT_EQ(sa.size(), sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i) ExpectSamePeople(sa[i].people, sb[i].people, "skeletons");
  }
  ExpectPrefix(indexed, samples_.size(), "indexed");
}

// After a power cut a file system may leave the last allocated blocks zero-filled: those
// zeros are a cut, not damage.
TEST_F(RecordingTruncation, ZeroFilledTailIsACut) {
  const std::uint64_t index_at = samples_.back().byte_offset + samples_.back().byte_size;
  testing_rec::WriteBytes(cut_, bytes_.substr(0, samples_[20].byte_offset + 5) + std::string(4096, '\0'));
  const RecordingReader reader(cut_);
  ASSERT_EQ(reader.warnings().size(), 1u);
  EXPECT_THAT(reader.warnings()[0], HasSubstr("20 whole samples"));
  ExpectPrefix(reader, 20, "zero tail");
  testing_rec::WriteBytes(cut_, bytes_.substr(0, index_at) + std::string(10, '\0'));
  EXPECT_EQ(RecordingReader(cut_).sample_count(), samples_.size());
}

}  // namespace
}  // namespace tcap
