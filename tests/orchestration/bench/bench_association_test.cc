// tcap bench association prints the per-stage table for a real sequence.
#include <gtest/gtest.h>

#include <sstream>

#include "orchestration/bench/bench_association.h"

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

}  // namespace
}  // namespace tcap
