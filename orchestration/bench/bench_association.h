#pragma once
/// @file `tcap bench association`: per-frame cost of association, triangulation, tracking.

#include <ostream>
#include <string>

#include "fusion/association/association_options.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunBenchAssociation.
struct BenchAssociationArgs {
  std::string calibration;
  std::string detections;
  int repeats = 5;  ///< full passes over the sequence; statistics pool all passes
  AssociationOptions options;
};

/// Replays the sequence `repeats` times on one thread (loading excluded) and prints, per
/// stage (association, triangulation, tracking, their total), the median, p90 and max
/// milliseconds per frame, plus the median of the per-pass mean. Returns the exit code.
int RunBenchAssociation(const BenchAssociationArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench association` under the `bench` subcommand (command.h).
void AddBenchAssociationCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
