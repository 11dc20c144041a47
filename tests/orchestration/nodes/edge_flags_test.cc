// tcap-edge's start time: a flag, or TCAP_START_NS for container deployments (the rendered
// compose and Kubernetes files pass the rig's start through the environment).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "orchestration/nodes/node_commands.h"

namespace tcap {
namespace {

long long ParsedStart(std::vector<std::string> argv) {
  CLI::App app;
  EdgeArgs args;
  AddEdgeFlags(app, &args);
  std::reverse(argv.begin(), argv.end());  // CLI11 parses a reversed vector
  app.parse(argv);
  return args.start_wall_ns;
}

TEST(EdgeFlags, StartTimeComesFromTheEnvironmentUnlessGiven) {
  unsetenv("TCAP_START_NS");
  EXPECT_EQ(ParsedStart({"--camera", "0"}), 0);
  setenv("TCAP_START_NS", "1700000000000000000", 1);
  EXPECT_EQ(ParsedStart({"--camera", "0"}), 1700000000000000000LL);
  EXPECT_EQ(ParsedStart({"--camera", "0", "--start-at-ns", "5"}), 5);
  unsetenv("TCAP_START_NS");
}

}  // namespace
}  // namespace tcap
