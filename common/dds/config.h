#pragma once
/// @file Cyclone DDS XML configurations: the two shipped files (config/loopback.xml,
/// config/lan-unicast.xml, embedded in the library at build time so a node needs no file
/// at run time) and the helpers that fill in a LAN peer list.

#include <string>
#include <string_view>
#include <vector>

namespace tcap::dds {

/// The comment inside <Peers> of lan-unicast.xml that is replaced by <Peer> elements.
inline constexpr std::string_view kPeersMarker = "<!-- tcap:peers -->";
/// Environment variable read by ResolveConfig when a config still holds kPeersMarker:
/// hosts (names or addresses, optionally host:port) separated by commas or spaces.
inline constexpr const char* kPeersEnvVar = "TCAP_DDS_PEERS";

/// The text of config/loopback.xml: loopback interface only, no multicast, unicast
/// discovery on 127.0.0.1. For single-machine clusters and tests.
const std::string& LoopbackConfigXml();

/// The text of config/lan-unicast.xml, still holding kPeersMarker.
const std::string& LanUnicastTemplateXml();

/// lan-unicast.xml with `peers` as its unicast peer list and, when `network_interface` is
/// not empty, that interface (a name such as "eth0", or an IPv4 address) instead of
/// automatic selection. This is what the cluster config uses to give each node its config.
/// @throws std::invalid_argument for an empty peer list or a peer/interface that is not a
/// plain host name, address or host:port (so the XML cannot be broken by a bad entry).
std::string LanUnicastConfigXml(const std::vector<std::string>& peers, std::string_view network_interface = {});

/// Replaces kPeersMarker in `xml` by one `<Peer address="..."/>` per entry of `peers`.
/// @throws std::invalid_argument when `xml` has no marker or a peer is malformed (see
/// LanUnicastConfigXml).
std::string FillPeers(std::string_view xml, const std::vector<std::string>& peers);

/// Splits a peer list such as "10.0.0.2, 10.0.0.3 fusion:7410" at commas and whitespace;
/// empty entries are dropped.
std::vector<std::string> ParsePeerList(std::string_view list);

/// The config named `name`: "loopback" or "lan-unicast" (the latter needs `peers`).
/// @throws std::invalid_argument for another name or, for lan-unicast, as LanUnicastConfigXml.
std::string ConfigXmlByName(std::string_view name, const std::vector<std::string>& peers = {});

/// Turns the config argument of ParticipantOptions into XML text for dds_create_domain:
/// inline XML (first non-blank character '<') is returned as is; otherwise `config` is a
/// path, with or without a file:// prefix, whose contents are read. Either way, a remaining
/// kPeersMarker is filled from the kPeersEnvVar environment variable.
/// @throws DdsError naming the file when it cannot be read, and naming kPeersEnvVar when the
/// config needs peers and the variable is unset or empty (or holds a malformed peer).
std::string ResolveConfig(std::string_view config);

}  // namespace tcap::dds
