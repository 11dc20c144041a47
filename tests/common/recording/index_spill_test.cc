// The recording index kept on disk while a recording is written: every entry comes back,
// grouped by frame in increasing order, offsets in the order added, across many blocks;
// the side file goes at close.
#include "common/recording/index_spill.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/io/io_error.h"

namespace tcap {
namespace {

TEST(IndexSpill, EveryEntryComesBackByFrameAcrossManyBlocks) {
  const std::string recording = ::testing::TempDir() + "/spill_" + std::to_string(getpid()) + ".tcaprec";
  IndexSpill spill;
  spill.Open(recording);
  EXPECT_EQ(spill.path(), recording + ".index-part");
  EXPECT_TRUE(std::filesystem::exists(spill.path()));
  // 20000 frames arriving out of order (two cameras a frame apart), ~100 blocks of entries.
  std::uint64_t offset = 100;
  for (std::int64_t f = 0; f < 20000; ++f) {
    spill.Add(f + 1, IndexedKind::kDetections, offset++);
    spill.Add(f, IndexedKind::kDetections, offset++);
    spill.Add(f, IndexedKind::kSkeletons, offset++);
    if (f % 2 == 0) spill.Add(f, IndexedKind::kParts, offset++);
  }
  const std::map<std::int64_t, FrameOffsets> index = spill.Collect();
  ASSERT_EQ(index.size(), 20001u);
  EXPECT_EQ(index.begin()->first, 0);
  EXPECT_EQ(index.rbegin()->first, 20000);
  std::size_t entries = 0;
  for (const auto& [frame, offsets] : index) {
    entries += offsets.detections.size() + offsets.skeletons.size() + offsets.parts.size();
    for (size_t i = 1; i < offsets.detections.size(); ++i) EXPECT_LT(offsets.detections[i - 1], offsets.detections[i]);
  }
  EXPECT_EQ(entries, 20000u * 3 + 10000u);
  // Frame 1: camera a's sample (added first, at 100), then camera b's (at 105, after frame 0's three and frame 2's).
  ASSERT_EQ(index.at(1).detections.size(), 2u);
  EXPECT_EQ(index.at(1).detections[0], 100u);
  EXPECT_EQ(index.at(1).detections[1], 105u);
  EXPECT_EQ(index.at(0).skeletons, std::vector<std::uint64_t>{102});
  EXPECT_EQ(index.at(0).parts, std::vector<std::uint64_t>{103});
  EXPECT_TRUE(index.at(1).parts.empty());
  spill.Discard();
  EXPECT_FALSE(std::filesystem::exists(recording + ".index-part"));
}

TEST(IndexSpill, AnUncreatableSideFileIsNamed) {
  IndexSpill spill;
  try {
    spill.Open("/proc/tcap-no/run.tcaprec");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("run.tcaprec.index-part"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcap
