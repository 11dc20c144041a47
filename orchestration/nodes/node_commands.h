#pragma once
/// @file The node executables' commands: `tcap-edge` and `tcap-fusion` (thin mains call
/// these). The simulation nodes (orchestration/sim: tcap-edge-sim, tcap-fusion-sim) run the
/// same commands over a SimulatedRig, so the product nodes link no synthetic code.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <ostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "edge/node/part_source.h"
#include "orchestration/nodes/dds_args.h"
#include "orchestration/nodes/summary_table.h"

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
  double max_lag_ms = 500;      ///< not paced: EdgeNodeOptions::max_lag_ms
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
  std::string metrics_token_file;  ///< the token /metrics scrapes present (needed off loopback)
  bool fit = false;            ///< fit SMPL-X bodies with the part observations, write <out>/smpl
  bool feedback = false;       ///< with fit: publish every view's visibility mask of the fitted bodies
  std::string dump_masks;      ///< with feedback: write each mask as <dir>/<frame>_<camera>.exr
  std::string vmc;             ///< with fit: stream the fitted people with VMC to HOST:PORT
  std::string viewer;          ///< serve the live 3D web viewer on HOST:PORT ("": off)
  std::string viewer_three;    ///< with viewer: the npm folder of three.js ("": the build's)
  std::string viewer_token_file;  ///< with viewer: the token file (needed off loopback)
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

/// One camera of a SimulatedRig: its detections of every frame and, when parts were asked
/// for and the world has them, its part source.
struct SimulatedCamera {
  std::vector<ViewDetections> detections;
  std::unique_ptr<PartSource> parts;
};

/// A rig a node builds instead of reading it from files: the simulation nodes' synthetic
/// worlds (orchestration/sim). The product nodes run without one.
struct SimulatedRig {
  std::string name;             ///< in messages, e.g. "synthetic"
  std::vector<Camera> cameras;  ///< names "0", "1", ...
  bool has_parts = false;       ///< whether `open` gives part sources
  /// Opens camera `index` (of `cameras`), with its part source when `parts`.
  std::function<SimulatedCamera(int index, bool parts)> open;
};

/// True when a command line asks a product node for a synthetic world (`--synthetic-*`),
/// which only the simulation nodes have: the main then says where to go instead of
/// CLI11's "arguments were not expected".
bool AsksForSimulation(int argc, char** argv);

/// Adds tcap-edge's flags (the camera, its input, parts, masks, pacing, DDS) to `app`.
void AddEdgeFlags(CLI::App& app, EdgeArgs* args);
/// Adds tcap-fusion's flags (calibration, output, assembly, fitting, feedback, DDS) to `app`.
void AddFusionFlags(CLI::App& app, FusionArgs* args);

/// Runs an edge node until its source ends or SIGINT/SIGTERM, on `rig` when given (then
/// its cameras and detections replace --calibration and --detections). Returns the exit
/// code (2 on bad input).
int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err, const SimulatedRig* rig = nullptr);
/// Runs the fusion node until `frames` frames are done, the edges fall silent, or
/// SIGINT/SIGTERM, for `rig`'s cameras when given (else --calibration's); prints a
/// per-camera delivery table. Returns the exit code.
int RunFusionCommand(const FusionArgs& args, std::ostream& out, std::ostream& err, const SimulatedRig* rig = nullptr);

}  // namespace tcap
