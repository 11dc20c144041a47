#include "common/dds/config.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/dds/error.h"

namespace tcap::dds {
namespace embedded {
// Defined in the build-generated config_files.cc (the XML files' text).
extern const char* const kLoopbackXml;
extern const char* const kLanUnicastXml;
}  // namespace embedded

namespace {

// Host names, IPv4/IPv6 addresses and host:port only: anything else (quotes, '<', spaces)
// could break the XML or inject elements into it.
bool IsPlainHost(std::string_view s) {
  if (s.empty() || s.size() > 253) return false;
  for (const unsigned char c : s)
    if (!(std::isalnum(c) || c == '.' || c == '-' || c == '_' || c == ':' || c == '[' || c == ']')) return false;
  return true;
}

void CheckHost(std::string_view s, std::string_view what) {
  if (!IsPlainHost(s))
    throw std::invalid_argument(std::string(what) + " '" + std::string(s) +
                                "' is not a host name, address or host:port");
}

bool IsIpv4(std::string_view s) {
  for (const unsigned char c : s)
    if (!(std::isdigit(c) || c == '.')) return false;
  return !s.empty();
}

}  // namespace

const std::string& LoopbackConfigXml() {
  static const std::string xml(embedded::kLoopbackXml);
  return xml;
}

const std::string& LanUnicastTemplateXml() {
  static const std::string xml(embedded::kLanUnicastXml);
  return xml;
}

std::vector<std::string> ParsePeerList(std::string_view list) {
  std::vector<std::string> peers;
  std::string current;
  for (const char c : list) {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
      if (!current.empty()) peers.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) peers.push_back(std::move(current));
  return peers;
}

std::string FillPeers(std::string_view xml, const std::vector<std::string>& peers) {
  const size_t at = xml.find(kPeersMarker);
  if (at == std::string_view::npos)
    throw std::invalid_argument("FillPeers: the config has no peer-list marker '" + std::string(kPeersMarker) + "'");
  std::string elements;
  for (size_t i = 0; i < peers.size(); ++i) {
    CheckHost(peers[i], "peer");
    if (i > 0) elements += "\n        ";
    elements += "<Peer address=\"" + peers[i] + "\"/>";
  }
  std::string out(xml.substr(0, at));
  out += elements;
  out += xml.substr(at + kPeersMarker.size());
  return out;
}

std::string LanUnicastConfigXml(const std::vector<std::string>& peers, std::string_view network_interface) {
  if (peers.empty())
    throw std::invalid_argument("LanUnicastConfigXml: the unicast peer list is empty; list at least the fusion host");
  std::string xml = FillPeers(LanUnicastTemplateXml(), peers);
  if (!network_interface.empty()) {
    CheckHost(network_interface, "network interface");
    static constexpr std::string_view kAuto = R"(<NetworkInterface autodetermine="true"/>)";
    const size_t at = xml.find(kAuto);
    if (at == std::string::npos) throw std::logic_error("lan-unicast.xml lost its NetworkInterface element");
    const std::string attribute = IsIpv4(network_interface) ? "address" : "name";
    xml.replace(at, kAuto.size(), "<NetworkInterface " + attribute + "=\"" + std::string(network_interface) + "\"/>");
  }
  return xml;
}

std::string ConfigXmlByName(std::string_view name, const std::vector<std::string>& peers) {
  if (name == "loopback") return LoopbackConfigXml();
  if (name == "lan-unicast") return LanUnicastConfigXml(peers);
  throw std::invalid_argument("unknown DDS config '" + std::string(name) + "': expected loopback or lan-unicast");
}

std::string ResolveConfig(std::string_view config) {
  const size_t first = config.find_first_not_of(" \t\r\n");
  std::string xml;
  if (first != std::string_view::npos && config[first] == '<') {
    xml = std::string(config);
  } else {
    std::string path(config);
    if (path.rfind("file://", 0) == 0) path.erase(0, 7);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DdsError("tcap::dds::ResolveConfig", "config file '" + path + "'", "cannot be opened");
    std::ostringstream text;
    text << in.rdbuf();
    xml = text.str();
  }
  if (xml.find(kPeersMarker) == std::string::npos) return xml;
  const char* env = std::getenv(kPeersEnvVar);
  const std::vector<std::string> peers = ParsePeerList(env ? env : "");
  if (peers.empty())
    throw DdsError("tcap::dds::ResolveConfig", "environment variable " + std::string(kPeersEnvVar),
                   "the config needs a unicast peer list: set it to the hosts of the rig, e.g. 10.0.0.2,10.0.0.3");
  try {
    return FillPeers(xml, peers);
  } catch (const std::invalid_argument& e) {
    throw DdsError("tcap::dds::ResolveConfig", "environment variable " + std::string(kPeersEnvVar), e.what());
  }
}

}  // namespace tcap::dds
