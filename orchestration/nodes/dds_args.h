#pragma once
/// @file What every long-running tcap command shares: the DDS transport arguments
/// (--domain, --dds-config, --peers, --security) and their one translation into participant options,
/// and the clean stop on SIGINT/SIGTERM.

#include <CLI/CLI.hpp>
#include <atomic>
#include <string>

#include "common/dds/participant.h"

namespace tcap {

/// Transport arguments shared by every node and tool.
struct DdsArgs {
  int domain = 0;                    ///< DDS domain id
  std::string config = "loopback";   ///< "loopback", "lan-unicast" (with peers) or an XML file
  std::string peers;                 ///< unicast peers for lan-unicast, comma separated
  /// DDS Security: the node's folder from `tcap security init` (DIR/<node>); empty: off.
  std::string security;
};

/// The participant options for `args`: the shipped configs by name (lan-unicast filled with
/// `peers`), anything else passed on as inline XML or a file path (see ParticipantOptions).
/// @throws std::invalid_argument for lan-unicast with a missing or malformed peer list.
dds::ParticipantOptions ParticipantFrom(const DdsArgs& args);

/// Adds --domain, --dds-config, --peers and --security to a command line parser.
void AddDdsFlags(CLI::App& app, DdsArgs* args);

/// Makes SIGINT and SIGTERM set the returned flag (a command then finishes its frame and
/// stops cleanly instead of dying mid-write). One flag for the process.
const std::atomic<bool>& StopOnSignals();

}  // namespace tcap
