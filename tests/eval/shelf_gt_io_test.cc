#include "eval/shelf_gt_io.h"

#include <set>

#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ReplaceOnce;
using testing_io::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(IoShelfGtTest, LoadsShelfDevGroundTruth) {
  const ShelfGroundTruth gt = LoadShelfGroundTruth(TCAP_SHARED_DIR "/data/shelf/gt_dev.txt");
  ASSERT_EQ(gt.size(), 150u);
  int persons = 0;
  for (const auto& frame : gt) {
    EXPECT_LE(frame.size(), 3u);
    for (const ShelfPerson& p : frame) {
      EXPECT_GE(p.id, 0);
      EXPECT_LE(p.id, 3);
      // Joint 14 (pelvis) is the midpoint of the hips (FORMAT.md 5).
      EXPECT_LT((p.joints.col(14) - 0.5 * (p.joints.col(2) + p.joints.col(3))).norm(), 1e-4);
      EXPECT_GT(p.joints.row(2).minCoeff(), -0.2);  // z up, floor near 0
      EXPECT_LT(p.joints.row(2).maxCoeff(), 2.0);
      ++persons;
    }
  }
  EXPECT_GT(persons, 150);
  EXPECT_EQ(gt[0].size(), 2u);
  EXPECT_EQ(gt[0][0].id, 0);
  EXPECT_NEAR(gt[0][0].joints(0, 0), -0.143044, 1e-9);
  EXPECT_NEAR(gt[0][0].joints(2, 14), 0.742445, 1e-9);
}

std::string Row(double v) {
  std::string s;
  for (int j = 0; j < 15; ++j) s += std::to_string(v + 0.01 * j) + (j < 14 ? " " : "\n");
  return s;
}

// Two frames: frame 0 holds actor 2 (lines 3..7), frame 1 is empty (line 8).
std::string Small() { return "15 2\n1\n2\n" + Row(1.1) + Row(2.2) + Row(3.3) + Row(1.0) + "0\n"; }

TEST(IoShelfGtTest, ParsesSmallFile) {
  ScratchDir dir;
  const ShelfGroundTruth gt = LoadShelfGroundTruth(dir.Write("gt.txt", Small()));
  ASSERT_EQ(gt.size(), 2u);
  ASSERT_EQ(gt[0].size(), 1u);
  EXPECT_TRUE(gt[1].empty());
  EXPECT_EQ(gt[0][0].id, 2);
  EXPECT_NEAR(gt[0][0].joints(1, 3), 2.23, 1e-12);
  EXPECT_NEAR(gt[0][0].joints(2, 14), 3.44, 1e-12);
}

TEST(IoShelfGtTest, ErrorsNameFileAndLine) {
  ScratchDir dir;
  const std::string good = Small();
  auto load = [&](const std::string& name, const std::string& text) { return LoadShelfGroundTruth(dir.Write(name, text)); };
  EXPECT_IO_ERROR(load("trunc.txt", good.substr(0, good.find("2.210000"))),
                  AllOf(HasSubstr("trunc.txt:5: frame 0, person 0 (id 2): expected 15 y values"), HasSubstr("truncated")));
  EXPECT_IO_ERROR(load("joints.txt", ReplaceOnce(good, "15 2", "19 2")),
                  AllOf(HasSubstr("joints.txt:1: header: joint count 19"), HasSubstr("15 joints")));
  EXPECT_IO_ERROR(load("frames.txt", ReplaceOnce(good, "15 2", "15 3")), AllOf(HasSubstr("frames.txt:"), HasSubstr("frame 2"), HasSubstr("truncated")));
  EXPECT_IO_ERROR(load("trailing.txt", ReplaceOnce(good, "15 2", "15 1")), AllOf(HasSubstr("trailing.txt:8"), HasSubstr("after 1 frames")));
  EXPECT_IO_ERROR(load("nan.txt", ReplaceOnce(good, "3.310000", "nan")),
                  AllOf(HasSubstr("nan.txt:6: frame 0, person 0 (id 2): expected 15 z values"), HasSubstr("non-finite")));
  EXPECT_IO_ERROR(load("count.txt", ReplaceOnce(good, "15 2\n1\n", "15 2\n100\n")),
                  HasSubstr("count.txt:2: frame 0: person count 100 is outside 0..64"));
  EXPECT_IO_ERROR(load("id.txt", ReplaceOnce(good, "\n2\n", "\n-2\n")), HasSubstr("id.txt:3: frame 0, person 0: actor id -2 is outside"));
  EXPECT_IO_ERROR(load("noid.txt", ReplaceOnce(good, "\n2\n", "\nx\n")),
                  AllOf(HasSubstr("noid.txt:3: frame 0, person 0: expected the actor id (an integer)"), HasSubstr("found 'x'")));
}

// Issue 18: `eval --gt /dev/zero` read 1 GB; a folder where a file belongs aborted.
TEST(IoShelfGtTest, DevicesAndFoldersAreRefusedBeforeReading) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadShelfGroundTruth("/dev/zero"), AllOf(HasSubstr("/dev/zero"), HasSubstr("not a regular file")));
  std::filesystem::create_directories(dir.Path("gt.txt"));
  EXPECT_IO_ERROR(LoadShelfGroundTruth(dir.Path("gt.txt")), AllOf(HasSubstr("gt.txt"), HasSubstr("is a folder")));
}

}  // namespace
}  // namespace tcap
