#pragma once
/// @file `tcap security init --config RIG.yaml --out DIR`: a CA, node identities,
/// governance and per-node permissions for the rig's DDS Security (orchestration/security).

#include "orchestration/cli/command.h"

namespace CLI {
class App;
}

namespace tcap {

/// Registers `tcap security init` (see command.h).
void AddSecurityCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap
