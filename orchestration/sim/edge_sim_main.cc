// tcap-edge-sim: tcap-edge over a synthetic world (orchestration/sim/simulated_rig.h) for
// tests, benchmarks and the demo; every tcap-edge flag applies.
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/nodes/option_checks.h"
#include "orchestration/sim/simulated_rig.h"

int main(int argc, char** argv) {
  tcap::EdgeArgs args;
  tcap::SimulationArgs simulation;
  CLI::App app{"tcap-edge-sim: a simulated camera's edge node: a synthetic world's detections (and hand/face "
               "observations) over DDS"};
  tcap::AddEdgeFlags(app, &args);
  tcap::AddSimulationFlags(app, &simulation);
  tcap::RefuseNonFiniteNumbers(app);
  CLI11_PARSE(app, argc, argv);
  if (!simulation.enabled()) {
    std::cerr << "tcap-edge-sim: give --synthetic-cameras N or --synthetic-total SCENARIO (else run tcap-edge)\n";
    return 2;
  }
  try {
    const std::optional<tcap::SimulatedRig> rig = tcap::SimulatedRigFor(simulation, args.fps);
    return tcap::RunEdgeCommand(args, std::cout, std::cerr, &*rig);
  } catch (const std::exception& e) {
    std::cerr << "tcap-edge-sim: " << e.what() << "\n";
    return 2;
  }
}
