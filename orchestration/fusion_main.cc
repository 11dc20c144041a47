// tcap-fusion: the fusion node (thin main over orchestration/node_commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/node_commands.h"

int main(int argc, char** argv) {
  tcap::FusionArgs args;
  CLI::App app{"tcap-fusion: assembles frames from every camera over DDS and tracks people in 3D"};
  app.add_option("--calibration", args.calibration, "Calibration file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", args.out, "Output folder (keypoints3d/NNNNNN.json)");
  app.add_option("--frames", args.frames, "Stop after this many frames (-1: until the edges fall silent)")
      ->capture_default_str();
  app.add_option("--deadline-ms", args.deadline_ms, "Frame assembly deadline (ms)")->capture_default_str();
  app.add_option("--idle-timeout", args.idle_timeout_s, "Stop when no detection arrived for this long (s)")
      ->capture_default_str();
  app.add_option("--fps", args.fps, "Frame rate of the rig (Hz)")->capture_default_str();
  app.add_option("--record", args.record, "Write a tcap recording of every sample (replay it with tcap replay --recording)");
  app.add_option("--domain", args.dds.domain, "DDS domain id")->capture_default_str();
  app.add_option("--dds-config", args.dds.config, "loopback, lan-unicast or a Cyclone XML file")->capture_default_str();
  app.add_option("--peers", args.dds.peers, "Unicast peers for lan-unicast (comma separated)");
  CLI11_PARSE(app, argc, argv);
  return tcap::RunFusionCommand(args, std::cout, std::cerr);
}
