// tcap-fusion: the fusion node (thin main over orchestration/nodes/node_commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/nodes/option_checks.h"
#include "orchestration/nodes/node_commands.h"

int main(int argc, char** argv) {
  tcap::FusionArgs args;
  CLI::App app{"tcap-fusion: assembles frames from every camera over DDS and tracks people in 3D"};
  tcap::AddFusionFlags(app, &args);
  if (tcap::AsksForSimulation(argc, argv)) {
    std::cerr << "tcap-fusion: synthetic worlds run on tcap-fusion-sim, which takes these flags and the --synthetic-* ones\n";
    return 2;
  }
  tcap::RefuseNonFiniteNumbers(app);
  CLI11_PARSE(app, argc, argv);
  if (args.calibration.empty()) {
    std::cerr << "tcap-fusion: give --calibration (synthetic rigs run on tcap-fusion-sim)\n";
    return 2;
  }
  return tcap::RunFusionCommand(args, std::cout, std::cerr);
}
