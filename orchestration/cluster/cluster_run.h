#pragma once
/// @file `tcap cluster`: a whole rig on this machine (fusion + one edge per camera), from
/// the cluster config, supervised, with a summary at the end.

#include <ostream>
#include <string>
#include <vector>

#include "orchestration/cluster/cluster_config.h"
#include "orchestration/cluster/supervisor.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunCluster.
struct ClusterRunArgs {
  std::string config;   ///< cluster YAML
  std::string out;      ///< output folder: keypoints3d/, logs/, run.tcaprec, summary.json
  long long frames = -1;  ///< overrides the config's frame count
  std::string bin_dir;  ///< where tcap-edge and tcap-fusion are (default: next to this program)
};

/// The DDS Security folder of `node` ("fusion", "edge-<camera>", "monitor") in a secured
/// rig (config.security/<node>); empty when the rig is not secured.
std::string NodeSecurity(const ClusterConfig& config, const std::string& node);

/// The command lines of the rig's nodes, fusion first (exposed for tests and for
/// `tcap cluster render`, which starts the same programs in containers).
std::vector<ProcessSpec> ClusterProcesses(const ClusterConfig& config, const ClusterRunArgs& args,
                                          long long start_wall_ns);

/// Starts fusion and the edges, restarts crashed nodes with backoff, ends when fusion is
/// done (or on SIGINT/SIGTERM, stopping every node cleanly), writes out/summary.json
/// (frames, per-camera delivery, per-node latency and restarts, and under "frames" where
/// frames were lost: cluster_losses.h) and prints the table.
/// Returns the exit code: 0 when fusion finished cleanly and no edge lost a frame to
/// overload; kExitFramesLost when fusion finished but edges did; 1 when fusion failed;
/// 130 when stopped by a signal; 2 for a bad config.
int RunCluster(const ClusterRunArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap cluster` and `tcap cluster render` (command.h).
void AddClusterCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
