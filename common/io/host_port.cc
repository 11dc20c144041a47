#include "common/io/host_port.h"

#include <charconv>

namespace tcap {

std::optional<HostPort> ParseHostPort(std::string_view text) {
  const size_t colon = text.rfind(':');
  // A bare IPv6 address ("::1") has colons but no port; only "]:" ends its host part.
  if (colon != std::string_view::npos && !text.empty() && text.front() == '[' &&
      (colon == 0 || text[colon - 1] != ']'))
    return std::nullopt;
  const std::string_view digits = colon == std::string_view::npos ? text : text.substr(colon + 1);
  int port = -1;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || port < 0 || port > 65535)
    return std::nullopt;
  return HostPort{colon == std::string_view::npos ? std::string() : std::string(text.substr(0, colon)), port};
}

}  // namespace tcap
