// tcap-edge: one camera's edge node (thin main over orchestration/node_commands.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/node_commands.h"

int main(int argc, char** argv) {
  tcap::EdgeArgs args;
  CLI::App app{"tcap-edge: publishes one camera's body detections (and hand/face observations) over DDS"};
  app.add_option("--camera", args.camera, "Camera name (a key of the calibration)")->required();
  app.add_option("--calibration", args.calibration, "Calibration file (with --detections)")->check(CLI::ExistingFile);
  app.add_option("--detections", args.detections, "Recorded detections folder (as for tcap replay)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--video", args.video, "The camera's video file, run through the body detector (with --calibration)")
      ->check(CLI::ExistingFile);
  app.add_option("--images", args.images, "The camera's image folder or printf pattern, run through the body detector");
  app.add_option("--device", args.device, "The camera's capture device number, run through the body detector")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--models", args.models, "With --video, --images or --device: the folder tcap models import wrote")
      ->capture_default_str();
  app.add_option("--body-model", args.body_model, "MoveNet MultiPose input size: 256, or 384x640 for 16:9 frames")
      ->check(CLI::IsMember({"256", "384x640"}))
      ->capture_default_str();
  app.add_option("--body-layout", args.body_layout,
                 "With camera input: COCO17 (MoveNet's own) or BODY25 (for --parts and fusion's --fit)")
      ->capture_default_str();
  app.add_option("--hand-model", args.hand_model, "With camera input and --parts: hand landmark network, full or lite")
      ->capture_default_str();
  app.add_flag("!--no-palm", args.palm_detector,
               "With camera input and --parts: the wrist RoI is the hand box (no palm detector)");
  app.add_option("--palm-model", args.palm_model,
                 "With camera input and --parts: the palm detector's input, handdetect-128, handdetect-192 or "
                 "handdetect (256)")
      ->check(CLI::IsMember({"handdetect-128", "handdetect-192", "handdetect"}))
      ->capture_default_str();
  app.add_flag("!--no-track", args.track,
               "With camera input and --parts: detect hands and faces afresh every frame (no tracking)");
  app.add_option("--search-interval", args.search_interval,
                 "With camera input and --parts: frames between searches of a hand or face RoI where nothing is "
                 "tracked")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--fps", args.fps, "Publishing rate (Hz)")->capture_default_str();
  app.add_option("--first-frame", args.first_frame, "First frame")->capture_default_str();
  app.add_option("--last-frame", args.last_frame, "Last frame (inclusive, -1 = end)")->capture_default_str();
  app.add_option("--start-at-ns", args.start_wall_ns,
                 "Wall-clock capture time of the first frame, ns since the epoch (same for every edge of a rig)");
  tcap::AddDdsFlags(app, &args.dds);
  tcap::AddSyntheticRigFlags(app, &args.synthetic);
  tcap::AddSyntheticTotalFlag(app, &args.total);
  app.add_option("--parts", args.parts,
                 "Hand and face bootstrapping: off, sync (RoIs from the frame's own skeletons, waiting for them) "
                 "or pipelined (RoIs from the previous frame's skeletons, no wait); needs --synthetic-total, or camera "
                 "input with --body-layout BODY25")
      ->check(CLI::IsMember({"off", "sync", "pipelined"}))
      ->capture_default_str();
  app.add_option("--skeleton-deadline-ms", args.skeleton_deadline_ms,
                 "Sync parts: how long to wait for a frame's skeletons before skipping its parts (ms)")
      ->capture_default_str();
  app.add_flag("--use-masks", args.use_masks,
               "Attach the occupancy priors of the masks fusion sends (tcap-fusion --feedback) to the detections");
  app.add_option("--mask-max-age", args.mask_max_age, "Frames a received mask stays usable")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--dump-masks", args.dump_masks,
                 "With --use-masks: write each received mask as OpenEXR to DIR/<frame>_<camera index>.exr");
  app.add_option("--summary", args.summary, "Write the run's summary as JSON to this file");
  app.add_option("--offset", args.offset, "Camera input: rig frame f is the input's frame f + OFFSET")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_flag("--paced", args.paced,
               "Recorded input under flow control: send frame t once fusion (run with --recorded) acknowledged "
               "frame t - 1; no frame is dropped for lateness");
  app.add_option("--ack-timeout", args.ack_timeout_s, "With --paced: longest wait for fusion's acknowledgement (s)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const bool camera_input = !args.video.empty() || !args.images.empty() || args.device >= 0;
  if (!args.synthetic.enabled() && !args.total.enabled() &&
      (args.calibration.empty() || (args.detections.empty() && !camera_input))) {
    std::cerr << "tcap-edge: give --calibration with --detections, --video, --images or --device; "
                 "--synthetic-cameras N or --synthetic-total SCENARIO\n";
    return 2;
  }
  return tcap::RunEdgeCommand(args, std::cout, std::cerr);
}
