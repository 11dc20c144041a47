// tcap-fusion's verdict on a run: a run that produced no person never ends as a silent
// success, and a run where most views were missing says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>

#include "orchestration/node_commands.h"

namespace tcap {
namespace {

TEST(FusionCommand, ARunThatProducedNoPersonExitsWithItsOwnStatusAndSaysWhy) {
  FusionArgs args;
  args.synthetic.cameras = 3;  // a rig, but no edge ever sends
  args.idle_timeout_s = 0.2;   // gives up after 6 x this without a first sample
  args.dds.domain = 170 + getpid() % 10;  // only health (the monitor tests) may share it
  std::ostringstream out, err;
  EXPECT_EQ(RunFusionCommand(args, out, err), kExitNoPeople);
  EXPECT_THAT(err.str(), ::testing::HasSubstr("no person was produced in 0 frames"));
  EXPECT_THAT(err.str(), ::testing::HasSubstr("--domain"));
}

}  // namespace
}  // namespace tcap
