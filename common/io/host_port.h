#pragma once
/// @file Network addresses as flags and configs give them: "HOST:PORT", "[IPV6]:PORT" or a
/// bare "PORT". One parser for the metrics endpoint, the web viewer and the VMC stream; each
/// caller says which forms it takes and words its own error.

#include <optional>
#include <string>
#include <string_view>

namespace tcap {

/// A parsed address. `host` is empty for a bare port; a bracketed IPv6 host keeps its brackets.
struct HostPort {
  std::string host;
  int port = 0;  ///< 0..65535
};

/// Splits `text` at its last colon; nullopt when the port is not a number in 0..65535 or a
/// host opened with '[' is not closed by "]:" (a bare IPv6 address has no port).
std::optional<HostPort> ParseHostPort(std::string_view text);

}  // namespace tcap
