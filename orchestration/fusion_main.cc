// tcap-fusion: the fusion node (thin main over orchestration/node_commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "fusion/node/health_exporter.h"
#include "orchestration/node_commands.h"

int main(int argc, char** argv) {
  tcap::FusionArgs args;
  CLI::App app{"tcap-fusion: assembles frames from every camera over DDS and tracks people in 3D"};
  app.add_option("--calibration", args.calibration, "Calibration file")->check(CLI::ExistingFile);
  app.add_option("--out", args.out, "Output folder (keypoints3d/NNNNNN.json)");
  app.add_option("--layout", args.layout,
                 "Joint layout the edges send: BODY25 (recorded, synthetic) or COCO17 (edges on camera frames)")
      ->check(CLI::IsMember({"BODY25", "COCO17"}))
      ->capture_default_str();
  app.add_option("--frames", args.frames, "Stop after this many frames (-1: until the edges fall silent)")
      ->capture_default_str();
  app.add_option("--deadline-ms", args.deadline_ms, "Frame assembly deadline (ms)")->capture_default_str();
  app.add_option("--idle-timeout", args.idle_timeout_s, "Stop when no detection arrived for this long (s)")
      ->capture_default_str();
  app.add_option("--fps", args.fps, "Frame rate of the rig (Hz)")->capture_default_str();
  app.add_flag("--recorded", args.recorded,
               "Recorded sources (video files, image folders) under flow control: every frame is taken whole from "
               "every live edge (edges run with --paced); no deadline");
  app.add_flag("--expect-parts", args.expect_parts,
               "With --recorded and --fit: fit a frame once every view's part sample arrived (edges with --parts)");
  app.add_option("--stall", args.stall_s, "With --recorded: how long a silent edge is waited for before it is dropped (s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--record", args.record, "Write a tcap recording of every sample (replay it with tcap replay --recording)");
  // Off unless asked: several fusion nodes on one machine (tests, local clusters) would
  // otherwise race for the same port. A bare --metrics means the default address.
  app.add_option("--metrics", args.metrics,
                 "Serve the cluster's health as Prometheus metrics on HOST:PORT (bare flag: " +
                     std::string(tcap::kDefaultMetricsAddress) + "; port 0: off)")
      ->expected(0, 1)
      ->default_str(std::string(tcap::kDefaultMetricsAddress));
  tcap::AddDdsFlags(app, &args.dds);
  tcap::AddSyntheticRigFlags(app, &args.synthetic);
  tcap::AddSyntheticTotalFlag(app, &args.total);
  app.add_flag("--fit", args.fit,
               "Fit SMPL-X bodies (built-in model) with the edges' hand and face observations; writes "
               "<out>/smpl/NNNNNN.json one frame after the skeletons");
  app.add_flag("--feedback", args.feedback,
               "With --fit: publish every view's visibility mask of the fitted bodies for the edges (--use-masks)");
  app.add_option("--dump-masks", args.dump_masks,
                 "With --feedback: write each mask as OpenEXR (tau per person) to DIR/<frame>_<camera>.exr");
  app.add_option("--summary", args.summary, "Write the run's summary as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  if (!args.synthetic.enabled() && !args.total.enabled() && args.calibration.empty()) {
    std::cerr << "tcap-fusion: give --calibration, --synthetic-cameras N or --synthetic-total SCENARIO\n";
    return 2;
  }
  return tcap::RunFusionCommand(args, std::cout, std::cerr);
}
