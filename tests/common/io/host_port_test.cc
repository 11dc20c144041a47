#include "common/io/host_port.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(UnitHostPort, SplitsHostAndPortOrTakesABarePort) {
  EXPECT_EQ(ParseHostPort("127.0.0.1:9464")->host, "127.0.0.1");
  EXPECT_EQ(ParseHostPort("127.0.0.1:9464")->port, 9464);
  EXPECT_EQ(ParseHostPort("9464")->host, "");
  EXPECT_EQ(ParseHostPort("9464")->port, 9464);
  EXPECT_EQ(ParseHostPort("[::1]:80")->host, "[::1]");
  EXPECT_EQ(ParseHostPort("0.0.0.0:0")->port, 0);
  for (const char* bad : {"", "host:", "host:x", "host:70000", "host:-1", "[::1]", "9464 ", "[::1:80"})
    EXPECT_FALSE(ParseHostPort(bad).has_value()) << bad;
}

}  // namespace
}  // namespace tcap
