#pragma once
/// @file The synthetic worlds as SimulatedRigs for the simulation nodes (tcap-edge-sim,
/// tcap-fusion-sim): every node builds the same world from the same `--synthetic-*` flags,
/// so edges and fusion agree on cameras and frames without files.

#include <CLI/CLI.hpp>
#include <optional>

#include "orchestration/nodes/node_commands.h"
#include "synthetic/rig_args.h"
#include "synthetic/total_rig_args.h"

namespace tcap {

/// The simulation flags: a synthetic rig, or a synthetic total-capture world.
struct SimulationArgs {
  SyntheticRigArgs synthetic;
  /// A synthetic total-capture world instead (only its scenario is read from here; seed,
  /// frames and a camera override come from `synthetic`).
  SyntheticTotalArgs total;
  bool enabled() const { return synthetic.enabled() || total.enabled(); }
};

/// Adds `--synthetic-cameras`, `--synthetic-people`, `--synthetic-seed`, `--synthetic-frames`
/// and `--synthetic-total SCENARIO` to a node's command line parser.
void AddSimulationFlags(CLI::App& app, SimulationArgs* args);

/// The total world `args` names, completed from the rig flags: seed, frames, and
/// `--synthetic-cameras` as a camera count override (0: the scenario's), at `fps`.
SyntheticTotalArgs CompleteTotalArgs(const SimulationArgs& args, double fps);

/// The rig the flags describe, at `fps`; nullopt when they describe none.
/// @throws std::invalid_argument for invalid arguments or an unknown scenario.
std::optional<SimulatedRig> SimulatedRigFor(const SimulationArgs& args, double fps);

}  // namespace tcap
