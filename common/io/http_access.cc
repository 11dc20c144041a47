#include "common/io/http_access.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/io/host_port.h"
#include "common/io/io_error.h"

namespace tcap {

bool IsLoopbackAddress(std::string_view address) {
  const std::optional<HostPort> parsed = ParseHostPort(address);
  if (!parsed) return false;
  const std::string& host = parsed->host;
  return host == "localhost" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

void RequireTokenOffLoopback(std::string_view what, std::string_view address, std::string_view token,
                             std::string_view fix) {
  if (!token.empty() || IsLoopbackAddress(address)) return;
  throw std::invalid_argument(std::string(what) + " " + std::string(address) +
                              " is reachable from the network and needs a token: " + std::string(fix) +
                              " (or bind to 127.0.0.1)");
}

std::string ReadTokenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot read the token file");
  std::ostringstream text;
  text << in.rdbuf();
  std::string token = text.str();
  const size_t first = token.find_first_not_of(" \t\r\n");
  const size_t last = token.find_last_not_of(" \t\r\n");
  token = first == std::string::npos ? std::string() : token.substr(first, last - first + 1);
  if (token.size() < 16 || token.find_first_of(" \t\r\n") != std::string::npos)
    throw IoError(path + ": the token must be one word of at least 16 characters (e.g. `openssl rand -hex 32 > " +
                  path + "`)");
  return token;
}

bool TokenMatches(std::string_view presented, std::string_view expected) {
  if (expected.empty()) return false;
  unsigned char diff = presented.size() == expected.size() ? 0 : 1;
  for (size_t i = 0; i < presented.size(); ++i)
    diff |= static_cast<unsigned char>(presented[i] ^ expected[i % expected.size()]);
  return diff == 0;
}

}  // namespace tcap
