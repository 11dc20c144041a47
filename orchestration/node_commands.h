#pragma once
/// @file The node executables' commands: `tcap-edge` and `tcap-fusion` (thin mains call these).

#include <CLI/CLI.hpp>
#include <ostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "orchestration/dds_args.h"
#include "orchestration/synthetic_rig.h"
#include "orchestration/synthetic_total.h"

namespace tcap {

/// Arguments of `tcap-edge`.
struct EdgeArgs {
  std::string camera;       ///< camera name in the calibration
  std::string calibration;
  std::string detections;   ///< the replay source: a detection folder as for `tcap replay`
  /// Instead of recorded detections: the camera's frames (with --calibration) through the
  /// MoveNet body backend (COCO17 detections; fusion needs --layout COCO17). One of these.
  std::string video;        ///< a video file
  std::string images;       ///< a folder of images (or a printf pattern)
  int device = -1;          ///< a capture device number (-1: none)
  std::string models = "build/models";  ///< the folder tcap models import wrote
  std::string body_model = "256";  ///< MoveNet input: "256" or "384x640" (16:9 frames)
  std::string body_layout = "COCO17";  ///< the detections' layout: COCO17 or BODY25 (needed by --parts and fusion's --fit)
  std::string hand_model = "full";     ///< with --parts on camera input: hand landmark network, full or lite
  bool palm_detector = true;           ///< with --parts on camera input: HandBackendOptions::palm_detector
  std::string palm_model = "handdetect-128";  ///< with --parts on camera input: HandBackendOptions::palm_model
  bool track = true;                   ///< with --parts on camera input: track hands and faces
  int search_interval = 2;             ///< with --parts on camera input: HandTrackingOptions::search_interval
  double fps = 25.0;
  int first_frame = 0, last_frame = -1;
  long long start_wall_ns = 0;  ///< common capture time of the first frame (0: now)
  SyntheticRigArgs synthetic;   ///< instead of calibration + detections
  /// Instead of calibration + detections: a synthetic total-capture world (only its
  /// scenario is read from here; seed, frames and a camera override come from `synthetic`).
  SyntheticTotalArgs total;
  std::string parts = "off";    ///< hand and face bootstrapping: "off", "sync" or "pipelined" (PartMode)
  double skeleton_deadline_ms = 40;  ///< sync mode: wait for the frame's skeletons at most this long
  /// Apply the visibility masks fusion sends (--feedback on fusion) to the detections as
  /// occupancy priors tau (EdgeNodeOptions::apply_mask).
  bool use_masks = false;
  int mask_max_age = 5;         ///< frames a mask stays usable (EdgeNodeOptions::mask_max_age)
  /// With use_masks: write every received mask once, rebuilt as an OccupancyMap, as
  /// <dir>/<frame 6 digits>_<camera index>.exr (WriteMaskExr). Empty: no dumps.
  std::string dump_masks;
  std::string summary;          ///< write the run's summary as JSON here
  /// Camera input: rig frame f is the input's frame f + offset (>= 0).
  int offset = 0;
  /// Recorded input under flow control (EdgeNodeOptions::paced; fusion runs --recorded).
  bool paced = false;
  double ack_timeout_s = 60;    ///< paced: EdgeNodeOptions::ack_timeout_s
  DdsArgs dds;
};

/// Arguments of `tcap-fusion`.
struct FusionArgs {
  std::string calibration;
  std::string out;
  std::string layout = "BODY25";  ///< the edges' joint layout (FusionNodeOptions::layout)
  long long frames = -1;     ///< stop after this many frames (-1: until the edges fall silent)
  double deadline_ms = 40;   ///< frame assembly deadline
  double idle_timeout_s = 5;
  double fps = 25.0;         ///< the rig's frame rate (tracking time step)
  std::string record;        ///< write a tcap recording of the run here
  std::string metrics;       ///< serve Prometheus /metrics here, e.g. 127.0.0.1:9464 (empty: off)
  SyntheticRigArgs synthetic;  ///< instead of a calibration file
  SyntheticTotalArgs total;    ///< or a synthetic total world's cameras (scenario only; see EdgeArgs::total)
  bool fit = false;            ///< fit SMPL-X bodies with the part observations, write <out>/smpl
  bool feedback = false;       ///< with fit: publish every view's visibility mask of the fitted bodies
  std::string dump_masks;      ///< with feedback: write each mask as <dir>/<frame>_<camera>.exr
  std::string summary;       ///< write the run's summary as JSON here
  /// Recorded sources under flow control (FusionNodeOptions::recorded): frames taken whole.
  bool recorded = false;
  bool expect_parts = false;  ///< with recorded and fit: wait for every view's part sample
  double stall_s = 0;         ///< recorded: how long a silent edge is waited for (0: default)
  DdsArgs dds;
};

/// tcap-fusion's exit status when it ran but produced no person in any frame (a run that
/// produced nothing never ends as a silent success). The supervisor does not restart it.
inline constexpr int kExitNoPeople = 3;

/// Adds the `--synthetic-*` flags of a synthetic rig to a node's command line parser.
void AddSyntheticRigFlags(CLI::App& app, SyntheticRigArgs* args);
/// Adds `--synthetic-total SCENARIO` (the seed and frame count are the rig flags').
void AddSyntheticTotalFlag(CLI::App& app, SyntheticTotalArgs* args);
/// The total world `total` names, completed from the rig flags: seed, frames, and
/// `--synthetic-cameras` as a camera count override (0: the scenario's), at `fps`.
SyntheticTotalArgs CompleteTotalArgs(SyntheticTotalArgs total, const SyntheticRigArgs& rig, double fps);

/// A node's rig, as its flags give it: the synthetic total world's cameras, the synthetic
/// world's, or the calibration file's (`total` and `synthetic` completed as above).
/// @throws what the world or the calibration reader throws.
std::vector<Camera> NodeRigCameras(const SyntheticTotalArgs& total, const SyntheticRigArgs& synthetic,
                                   const std::string& calibration);

/// Runs an edge node until its source ends or SIGINT/SIGTERM. Returns the exit code (2 on bad input).
/// Writes a node's run summary as JSON to `path` when one was asked for (empty: nothing).
/// @throws std::runtime_error when the file cannot be written.
void WriteNodeSummary(const std::string& path, const nlohmann::json& summary);

int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err);
/// Runs the fusion node until `frames` frames are done, the edges fall silent, or
/// SIGINT/SIGTERM; prints a per-camera delivery table. Returns the exit code.
int RunFusionCommand(const FusionArgs& args, std::ostream& out, std::ostream& err);

}  // namespace tcap
