#pragma once
/// @file The DDS transport arguments every tcap command shares (--domain, --dds-config,
/// --peers), and their one translation into participant options.

#include <string>

#include "common/dds/participant.h"

namespace tcap {

/// Transport arguments shared by every node and tool.
struct DdsArgs {
  int domain = 0;                    ///< DDS domain id
  std::string config = "loopback";   ///< "loopback", "lan-unicast" (with peers) or an XML file
  std::string peers;                 ///< unicast peers for lan-unicast, comma separated
};

/// The participant options for `args`: the shipped configs by name (lan-unicast filled with
/// `peers`), anything else passed on as inline XML or a file path (see ParticipantOptions).
/// @throws std::invalid_argument for lan-unicast with a missing or malformed peer list.
dds::ParticipantOptions ParticipantFrom(const DdsArgs& args);

}  // namespace tcap
