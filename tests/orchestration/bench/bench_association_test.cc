// tcap bench association prints the per-stage table for a real sequence.
#include <gtest/gtest.h>

#include <sstream>

#include "orchestration/bench/bench_association.h"
#include "orchestration/bench/bench_association_grid.h"

namespace tcap {
namespace {

const std::string kShelf = std::string(TCAP_SHARED_DIR) + "/data/shelf";

TEST(BenchAssociation, PrintsEveryStageForShelf) {
  BenchAssociationArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = kShelf + "/detection";
  args.repeats = 1;
  std::ostringstream out, err;
  ASSERT_EQ(RunBenchAssociation(args, out, err), 0) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("301 frames x 1 passes, 5 cameras"), std::string::npos) << text;
  for (const char* stage : {"association", "triangulation", "tracking", "total"})
    EXPECT_NE(text.find(std::string("\n") + stage), std::string::npos) << stage;
}

TEST(BenchAssociation, BadInputAndBadRepeatsExitWith2) {
  BenchAssociationArgs args;
  args.calibration = kShelf + "/calibration.json";
  args.detections = kShelf + "/no-such-folder";
  std::ostringstream out, err;
  EXPECT_EQ(RunBenchAssociation(args, out, err), 2);
  EXPECT_NE(err.str().find("tcap bench association"), std::string::npos);
  args.detections = kShelf + "/detection";
  args.repeats = 0;
  EXPECT_EQ(RunBenchAssociation(args, out, err), 2);
}

TEST(BenchAssociationGrid, CandidatePairsAreTheProductsOverViewPairsPerJoint) {
  const SkeletonLayout& layout = Body25Layout();
  FrameDetections frame(3, ViewDetections::Empty(layout.joint_count(), layout.limb_count()));
  frame[0].candidates[0].resize(2);
  frame[1].candidates[0].resize(3);
  frame[2].candidates[0].resize(1);
  frame[0].candidates[4].resize(4);  // one view only: nothing to pair
  EXPECT_EQ(CrossViewCandidatePairs(frame), 2 * 3 + 2 * 1 + 3 * 1);
}

TEST(BenchAssociationGrid, PrintsARowPerCellAndFindsThePeople) {
  BenchAssociationGridArgs args;
  args.views = {4, 6};
  args.people = {2};
  args.frames = 6;
  std::ostringstream out, err;
  ASSERT_EQ(RunBenchAssociationGrid(args, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("\n    4      2    2.0"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("\n    6      2    2.0"), std::string::npos) << out.str();
  args.people = {17};  // beyond the synthetic world's crowds
  EXPECT_EQ(RunBenchAssociationGrid(args, out, err), 2);
  EXPECT_NE(err.str().find("person_count"), std::string::npos) << err.str();
}

}  // namespace
}  // namespace tcap
