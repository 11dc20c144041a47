#include "orchestration/dds_args.h"

#include "common/dds/config.h"

namespace tcap {

dds::ParticipantOptions ParticipantFrom(const DdsArgs& args) {
  dds::ParticipantOptions o;
  o.domain_id = args.domain;
  if (args.config == "loopback" || args.config == "lan-unicast")
    o.config = dds::ConfigXmlByName(args.config, dds::ParsePeerList(args.peers));
  else
    o.config = args.config;
  return o;
}

}  // namespace tcap
