#pragma once
/// @file How a subcommand registers itself with the tcap CLI without growing RunCli: a
/// command file offers `void AddXCommand(CLI::App& app, CommandAction* action)`, which adds
/// its subcommand and options (its arguments owned by the subcommand's callback) and, when
/// the subcommand is parsed, sets `*action` to the function that runs it. RunCli runs the
/// action after parsing.

#include <functional>

namespace CLI {
class App;
}

namespace tcap {

/// Runs a parsed subcommand; returns the process exit code.
using CommandAction = std::function<int()>;

}  // namespace tcap
