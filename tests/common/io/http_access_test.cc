// Who may reach an HTTP endpoint: loopback addresses are open to this machine, every other
// address needs a token; token files must hold a real token.
#include "common/io/http_access.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/io/io_error.h"

namespace tcap {
namespace {

TEST(HttpAccess, LoopbackAddressesAreTheLocalOnes) {
  for (const char* a : {"127.0.0.1:9464", "127.3.4.5:1", "localhost:80", "[::1]:8088"})
    EXPECT_TRUE(IsLoopbackAddress(a)) << a;
  for (const char* a : {"0.0.0.0:9464", "9464", "10.0.0.2:9464", "[::]:80", "fusion:9464", "127.0.0.1", ""})
    EXPECT_FALSE(IsLoopbackAddress(a)) << a;
}

TEST(HttpAccess, OffLoopbackWithoutATokenIsRefusedNamingTheFix) {
  EXPECT_NO_THROW(RequireTokenOffLoopback("--metrics", "127.0.0.1:9464", "", "give --metrics-token-file"));
  EXPECT_NO_THROW(RequireTokenOffLoopback("--metrics", "0.0.0.0:9464", "0123456789abcdef", "x"));
  try {
    RequireTokenOffLoopback("--metrics", "0.0.0.0:9464", "", "give --metrics-token-file FILE");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--metrics 0.0.0.0:9464"), std::string::npos) << m;
    EXPECT_NE(m.find("--metrics-token-file FILE"), std::string::npos) << m;
  }
}

TEST(HttpAccess, TokenFilesHoldOneStrongWord) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("tcap_token_" + std::to_string(getpid()));
  std::ofstream(file) << "  0123456789abcdef0123\n";
  EXPECT_EQ(ReadTokenFile(file.string()), "0123456789abcdef0123");
  std::ofstream(file, std::ios::trunc) << "short\n";
  EXPECT_THROW(ReadTokenFile(file.string()), IoError);
  std::ofstream(file, std::ios::trunc) << "0123456789 abcdef0123\n";
  EXPECT_THROW(ReadTokenFile(file.string()), IoError);
  std::filesystem::remove(file);
  EXPECT_THROW(ReadTokenFile(file.string()), IoError);
}

TEST(HttpAccess, TokensMatchExactly) {
  EXPECT_TRUE(TokenMatches("0123456789abcdef", "0123456789abcdef"));
  EXPECT_FALSE(TokenMatches("0123456789abcdeg", "0123456789abcdef"));
  EXPECT_FALSE(TokenMatches("0123456789abcdef0", "0123456789abcdef"));
  EXPECT_FALSE(TokenMatches("0123456789abcde", "0123456789abcdef"));
  EXPECT_FALSE(TokenMatches("", ""));
}

}  // namespace
}  // namespace tcap
