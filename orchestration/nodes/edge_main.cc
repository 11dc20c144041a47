// tcap-edge: one camera's edge node (thin main over orchestration/nodes/node_commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/nodes/option_checks.h"
#include "orchestration/nodes/node_commands.h"

int main(int argc, char** argv) {
  tcap::EdgeArgs args;
  CLI::App app{"tcap-edge: publishes one camera's body detections (and hand/face observations) over DDS"};
  tcap::AddEdgeFlags(app, &args);
  if (tcap::AsksForSimulation(argc, argv)) {
    std::cerr << "tcap-edge: synthetic worlds run on tcap-edge-sim, which takes these flags and the --synthetic-* ones\n";
    return 2;
  }
  tcap::RefuseNonFiniteNumbers(app);
  CLI11_PARSE(app, argc, argv);
  const bool camera_input = !args.video.empty() || !args.images.empty() || args.device >= 0;
  if (args.calibration.empty() || (args.detections.empty() && !camera_input)) {
    std::cerr << "tcap-edge: give --calibration with --detections, --video, --images or --device "
                 "(synthetic rigs run on tcap-edge-sim)\n";
    return 2;
  }
  return tcap::RunEdgeCommand(args, std::cout, std::cerr);
}
