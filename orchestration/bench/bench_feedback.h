#pragma once
/// @file `tcap bench feedback`: the cost of the feedback masks per frame on one core — the
/// fitted bodies (here the synthetic total world's truth) posed with their meshes, rendered
/// into every view, their distance transforms, and each view's mask encoded for the wire
/// (MaskFromOccupancy + run-length ToWire), i.e. what the fusion node does after each fit.

#include <cstdint>
#include <ostream>
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of `tcap bench feedback`.
struct BenchFeedbackArgs {
  int views = 8;     ///< cameras of the rig
  int people = 4;    ///< people (the "interaction" scenario's 4, or "crowd"'s 7 beyond that)
  int repeats = 20;  ///< frames timed (distinct frames of the world's motion)
  uint64_t seed = 1;
};

/// Prints median and p90 ms per frame (and the encoded mask size). Returns the exit code.
int RunBenchFeedback(const BenchFeedbackArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench feedback` under the `bench` subcommand (command.h).
void AddBenchFeedbackCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap
