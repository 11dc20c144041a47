#pragma once
/// @file Who may reach tcap's HTTP endpoints (the Prometheus metrics, the web viewer): on a
/// loopback address anyone on the machine, anywhere else only with the endpoint's token.
/// The rule lives here so that every endpoint applies it the same way.

#include <string>
#include <string_view>

namespace tcap {

/// Whether `address` ("HOST:PORT", common/io/host_port.h) listens on loopback only:
/// localhost, 127.0.0.0/8 or [::1]. A bare port or 0.0.0.0 listens on every interface.
bool IsLoopbackAddress(std::string_view address);

/// Refuses an endpoint reachable from the network without a token.
/// @throws std::invalid_argument naming `what` (e.g. "--metrics"), the address and `fix`
/// (how to give a token) when `address` is not loopback and `token` is empty.
void RequireTokenOffLoopback(std::string_view what, std::string_view address, std::string_view token,
                             std::string_view fix);

/// The token in `path`: its text without surrounding whitespace.
/// @throws IoError naming the file when it cannot be read, or holds fewer than 16
/// characters or whitespace inside (a weak or mangled token).
std::string ReadTokenFile(const std::string& path);

/// Compares a presented token with the expected one in time independent of where they
/// first differ; false when `expected` is empty.
bool TokenMatches(std::string_view presented, std::string_view expected);

}  // namespace tcap
