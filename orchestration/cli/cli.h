#pragma once
/// @file The `tcap` command-line interface: subcommands replay, eval, bench, monitor.

namespace tcap {

/// Parses the command line and runs the chosen subcommand; returns the process exit code.
int RunCli(int argc, char** argv);

}  // namespace tcap
