#include "orchestration/nodes/node_commands.h"

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "fusion/node/health_exporter.h"
#include "orchestration/nodes/option_checks.h"

namespace tcap {
namespace {

/// The camera and its input: recorded detections, or frames for the body detector.
void AddEdgeInputFlags(CLI::App& app, EdgeArgs* args) {
  app.add_option("--camera", args->camera, "Camera name (a key of the calibration)")->required();
  app.add_option("--calibration", args->calibration, "Calibration file (with --detections)")->check(CLI::ExistingFile);
  app.add_option("--detections", args->detections, "Recorded detections folder (as for tcap replay)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--video", args->video, "The camera's video file, run through the body detector (with --calibration)")
      ->check(CLI::ExistingFile);
  app.add_option("--images", args->images, "The camera's image folder or printf pattern, run through the body detector");
  app.add_option("--device", args->device, "The camera's capture device number, run through the body detector")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--models", args->models, "With --video, --images or --device: the folder tcap models import wrote")
      ->capture_default_str();
  app.add_option("--body-model", args->body_model, "MoveNet MultiPose input size: 256, or 384x640 for 16:9 frames")
      ->check(CLI::IsMember({"256", "384x640"}))
      ->capture_default_str();
  app.add_option("--body-layout", args->body_layout,
                 "With camera input: COCO17 (MoveNet's own) or BODY25 (for --parts and fusion's --fit)")
      ->capture_default_str();
  app.add_option("--offset", args->offset, "Camera input: rig frame f is the input's frame f + OFFSET")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
}

/// Hand and face bootstrapping and its backends on camera input.
void AddEdgePartFlags(CLI::App& app, EdgeArgs* args) {
  app.add_option("--hand-model", args->hand_model, "With camera input and --parts: hand landmark network, full or lite")
      ->capture_default_str();
  app.add_flag("!--no-palm", args->palm_detector,
               "With camera input and --parts: the wrist RoI is the hand box (no palm detector)");
  app.add_option("--palm-model", args->palm_model,
                 "With camera input and --parts: the palm detector's input, handdetect-128, handdetect-192 or "
                 "handdetect (256)")
      ->check(CLI::IsMember({"handdetect-128", "handdetect-192", "handdetect"}))
      ->capture_default_str();
  app.add_flag("!--no-track", args->track,
               "With camera input and --parts: detect hands and faces afresh every frame (no tracking)");
  app.add_option("--search-interval", args->search_interval,
                 "With camera input and --parts: frames between searches of a hand or face RoI where nothing is "
                 "tracked")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--parts", args->parts,
                 "Hand and face bootstrapping: off, sync (RoIs from the frame's own skeletons, waiting for them) "
                 "or pipelined (RoIs from the previous frame's skeletons, no wait); needs camera input with "
                 "--body-layout BODY25, or a simulated rig with parts (tcap-edge-sim --synthetic-total)")
      ->check(CLI::IsMember({"off", "sync", "pipelined"}))
      ->capture_default_str();
  app.add_option("--skeleton-deadline-ms", args->skeleton_deadline_ms,
                 "Sync parts: how long to wait for a frame's skeletons before skipping its parts (ms)")
      ->check(FiniteRange(0, std::numeric_limits<double>::infinity()))->capture_default_str();
}

/// Timing, DDS, masks from fusion, pacing and the summary.
void AddEdgeRunFlags(CLI::App& app, EdgeArgs* args) {
  app.add_option("--fps", args->fps, "Publishing rate (Hz)")->check(FiniteAbove(0))->capture_default_str();
  app.add_option("--first-frame", args->first_frame, "First frame")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--last-frame", args->last_frame, "Last frame (inclusive, -1 = end)")->capture_default_str();
  // The environment form lets container deployments hand every edge the same start time.
  app.add_option("--start-at-ns", args->start_wall_ns,
                 "Wall-clock capture time of the first frame, ns since the epoch (same for every edge of a rig; "
                 "0: when fusion is found)")
      ->envname("TCAP_START_NS");
  AddDdsFlags(app, &args->dds);
  app.add_flag("--use-masks", args->use_masks,
               "Attach the occupancy priors of the masks fusion sends (tcap-fusion --feedback) to the detections");
  app.add_option("--mask-max-age", args->mask_max_age, "Frames a received mask stays usable")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--dump-masks", args->dump_masks,
                 "With --use-masks: write each received mask as OpenEXR to DIR/<frame>_<camera index>.exr");
  app.add_option("--summary", args->summary, "Write the run's summary as JSON to this file");
  app.add_flag("--paced", args->paced,
               "Recorded input under flow control: send frame t once fusion (run with --recorded) acknowledged "
               "frame t - 1; no frame is dropped for lateness");
  app.add_option("--ack-timeout", args->ack_timeout_s, "With --paced: longest wait for fusion's acknowledgement (s)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-lag-ms", args->max_lag_ms,
                 "Not paced: how far behind its frame clock the edge may fall before it skips to the newest due "
                 "frame (ms; skipped frames are counted)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
}

/// Calibration, output, assembly, recording, metrics and DDS.
void AddFusionRunFlags(CLI::App& app, FusionArgs* args) {
  app.add_option("--calibration", args->calibration, "Calibration file")->check(CLI::ExistingFile);
  app.add_option("--out", args->out, "Output folder (keypoints3d/NNNNNN.json)");
  app.add_option("--layout", args->layout,
                 "Joint layout the edges send: BODY25 (recorded, synthetic) or COCO17 (edges on camera frames)")
      ->check(CLI::IsMember({"BODY25", "COCO17"}))
      ->capture_default_str();
  app.add_option("--frames", args->frames, "Stop after this many frames (-1: until the edges fall silent)")
      ->check(CLI::Range(-1LL, std::numeric_limits<long long>::max()))->capture_default_str();
  app.add_option("--deadline-ms", args->deadline_ms, "Frame assembly deadline (ms)")
      ->check(FiniteRange(0, std::numeric_limits<double>::infinity()))->capture_default_str();
  app.add_option("--idle-timeout", args->idle_timeout_s, "Stop when no detection arrived for this long (s)")
      ->check(FiniteAbove(0))->capture_default_str();
  app.add_option("--fps", args->fps, "Frame rate of the rig (Hz)")->check(FiniteAbove(0))->capture_default_str();
  app.add_flag("--recorded", args->recorded,
               "Recorded sources (video files, image folders) under flow control: every frame is taken whole from "
               "every live edge (edges run with --paced); no deadline");
  app.add_flag("--expect-parts", args->expect_parts,
               "With --recorded and --fit: fit a frame once every view's part sample arrived (edges with --parts)");
  app.add_option("--stall", args->stall_s, "With --recorded: how long a silent edge is waited for before it is dropped (s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--record", args->record, "Write a tcap recording of every sample (replay it with tcap replay --recording)");
  // Off unless asked: several fusion nodes on one machine (tests, local clusters) would
  // otherwise race for the same port. A bare --metrics means the default address.
  app.add_option("--metrics", args->metrics,
                 "Serve the cluster's health as Prometheus metrics on HOST:PORT (bare flag: " +
                     std::string(kDefaultMetricsAddress) + "; port 0: off)")
      ->expected(0, 1)
      ->default_str(std::string(kDefaultMetricsAddress));
  app.add_option("--metrics-token-file", args->metrics_token_file,
                 "A file holding the token /metrics scrapes must give as basic-auth password (required when --metrics "
                 "is not on loopback)")
      ->check(CLI::ExistingFile);
  AddDdsFlags(app, &args->dds);
}

/// Fitting, feedback masks, the VMC stream, the live viewer and the summary.
void AddFusionFitFlags(CLI::App& app, FusionArgs* args) {
  app.add_flag("--fit", args->fit,
               "Fit SMPL-X bodies (built-in model) with the edges' hand and face observations; writes "
               "<out>/smpl/NNNNNN.json one frame after the skeletons");
  app.add_flag("--feedback", args->feedback,
               "With --fit: publish every view's visibility mask of the fitted bodies for the edges (--use-masks)");
  app.add_option("--dump-masks", args->dump_masks,
                 "With --feedback: write each mask as OpenEXR (tau per person) to DIR/<frame>_<camera>.exr");
  app.add_option("--vmc", args->vmc,
                 "With --fit: stream the fitted people live with the VMC protocol (OSC/UDP) to HOST:PORT, the first "
                 "person to PORT, the next to PORT + 1 (up to 4), e.g. 127.0.0.1:39539");
  app.add_option("--viewer", args->viewer,
                 "Serve the live 3D web viewer (skeletons, fitted bodies, cameras) on HOST:PORT, e.g. "
                 "127.0.0.1:8088 (port 0: a free one, printed)");
  app.add_option("--viewer-token-file", args->viewer_token_file,
                 "With --viewer: a file holding the token the browser gives once as ?token=... (required when --viewer "
                 "is not on loopback)")
      ->check(CLI::ExistingFile);
  app.add_option("--viewer-three", args->viewer_three,
                 "With --viewer: the npm folder of three.js (default: the build's build/npm/node_modules/three)");
  app.add_option("--summary", args->summary, "Write the run's summary as JSON to this file");
}

}  // namespace

bool AsksForSimulation(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]).starts_with("--synthetic")) return true;
  return false;
}

void AddEdgeFlags(CLI::App& app, EdgeArgs* args) {
  AddEdgeInputFlags(app, args);
  AddEdgePartFlags(app, args);
  AddEdgeRunFlags(app, args);
}

void AddFusionFlags(CLI::App& app, FusionArgs* args) {
  AddFusionRunFlags(app, args);
  AddFusionFitFlags(app, args);
}

}  // namespace tcap
