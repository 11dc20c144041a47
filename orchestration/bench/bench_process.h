#pragma once
/// @file `tcap bench process`: frames per second of `tcap process` on this machine, body
/// only and total (bodies, hands, faces, fit), and the per-view edge cost, as the median of
/// several runs (the machine may be shared and noisy).

#include <string>

#include "orchestration/cli/command.h"

namespace tcap {

/// Registers `tcap bench process` under the `bench` subcommand (command.h).
void AddBenchProcessCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
