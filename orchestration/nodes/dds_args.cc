#include "orchestration/nodes/dds_args.h"

#include <csignal>

#include "common/dds/config.h"

namespace tcap {

dds::ParticipantOptions ParticipantFrom(const DdsArgs& args) {
  dds::ParticipantOptions o;
  o.domain_id = args.domain;
  if (args.config == "loopback" || args.config == "lan-unicast")
    o.config = dds::ConfigXmlByName(args.config, dds::ParsePeerList(args.peers));
  else
    o.config = args.config;
  o.security = args.security;
  return o;
}

void AddDdsFlags(CLI::App& app, DdsArgs* args) {
  app.add_option("--domain", args->domain, "DDS domain id")->capture_default_str();
  app.add_option("--dds-config", args->config, "loopback, lan-unicast or a Cyclone XML file")->capture_default_str();
  app.add_option("--peers", args->peers, "Unicast peers for lan-unicast (comma separated)");
  app.add_option("--security", args->security,
                 "DDS Security: this node's folder from `tcap security init` (DIR/<node>: identity, governance, "
                 "permissions)")
      ->check(CLI::ExistingDirectory);
}

namespace {
std::atomic<bool> g_stop_requested{false};
void OnStopSignal(int) { g_stop_requested = true; }
}  // namespace

const std::atomic<bool>& StopOnSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return g_stop_requested;
}

}  // namespace tcap
