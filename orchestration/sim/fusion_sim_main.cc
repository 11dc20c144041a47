// tcap-fusion-sim: tcap-fusion for a synthetic world's rig (orchestration/sim/simulated_rig.h)
// for tests, benchmarks and the demo; every tcap-fusion flag applies.
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/nodes/option_checks.h"
#include "orchestration/sim/simulated_rig.h"

int main(int argc, char** argv) {
  tcap::FusionArgs args;
  tcap::SimulationArgs simulation;
  CLI::App app{"tcap-fusion-sim: the fusion node for a synthetic world's rig"};
  tcap::AddFusionFlags(app, &args);
  tcap::AddSimulationFlags(app, &simulation);
  tcap::RefuseNonFiniteNumbers(app);
  CLI11_PARSE(app, argc, argv);
  if (!simulation.enabled()) {
    std::cerr << "tcap-fusion-sim: give --synthetic-cameras N or --synthetic-total SCENARIO (else run tcap-fusion)\n";
    return 2;
  }
  try {
    const std::optional<tcap::SimulatedRig> rig = tcap::SimulatedRigFor(simulation, args.fps);
    return tcap::RunFusionCommand(args, std::cout, std::cerr, &*rig);
  } catch (const std::exception& e) {
    std::cerr << "tcap-fusion-sim: " << e.what() << "\n";
    return 2;
  }
}
