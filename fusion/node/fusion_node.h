#pragma once
/// @file The fusion node: detections of every camera in over DDS, frames assembled up to a
/// deadline, 4D association and tracking, skeletons out over DDS and to EasyMocap files;
/// optionally the edges' hand and face observations in and SMPL-X bodies fitted with them.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/check/calibration_checker.h"
#include "common/dds/participant.h"
#include "common/geometry/camera.h"
#include "fusion/assembly/frame_assembler.h"
#include "fusion/association/association_options.h"
#include "common/occupancy/occupancy_map.h"
#include "fusion/fitting/fitting_options.h"
#include "fusion/viewer/viewer_server.h"

namespace tcap {

/// Options of FusionNode.
struct FusionNodeOptions {
  std::string node_id = "fusion";
  /// The joint layout the edges send (FindLayout name): BODY25 for the recorded and
  /// synthetic rigs, COCO17 for edges running the MoveNet backend on camera frames
  /// (association and tracking are layout generic). Detections in another layout are
  /// rejected as malformed. The SMPL-X fit reads BODY25 skeletons only.
  std::string layout = "BODY25";
  /// Output folder; keypoints3d/NNNNNN.json are written there (empty: no files).
  std::string out;
  /// If set, every accepted detection sample, every part observations sample and every
  /// skeletons output is written to this tcap recording (common/recording), so the run can
  /// be replayed offline with its inputs.
  std::string record;
  /// Fit SMPL-X bodies (the built-in model, TotalFitter) to every processed frame with the
  /// part observations received for it, and write `<out>/smpl/NNNNNN.json` (needs `out`).
  /// One-frame fitting delay: frame t is fitted when frame t + 1 has been processed (or at
  /// the end of the run, after a short wait for late parts), because in synchronous part
  /// mode the edges bootstrap frame t only after receiving its skeletons, so its part
  /// observations arrive one round trip after fusion published them. Parts arriving after
  /// their frame was handed to the fitter are counted (parts_after_fit) and not used.
  /// Fits run on a worker thread (FitWorker) and never hold back the skeletons.
  bool fit = false;
  /// With fit: after fitting frame t, render every view's occupancy map of the fitted
  /// bodies' meshes (RenderOccupancy, the built-in model) and publish one VisibilityMask per
  /// camera (key: camera id, frame id t) for the edges to attach to frame t + 1.
  bool feedback = false;
  OccupancyOptions occupancy;  ///< of the feedback masks
  /// With feedback: also write every mask as OpenEXR to <dump_masks>/<frame 6 digits>_<camera>.exr
  /// (WriteMaskExr: one tau channel per person). Empty: no dumps.
  std::string dump_masks;
  FittingOptions fitting;  ///< of the fit; threads is forced to 1 (the network loop keeps a core)
  /// With fit: stream every fitted frame's people live with the VMC protocol to this
  /// "HOST:PORT" (fusion/export/vmc_sender.h: the first person to PORT, the next to PORT + 1,
  /// up to 4). Empty: no stream.
  std::string vmc;
  /// Serve the live 3D web viewer (fusion/viewer/live_viewer.h) on this "HOST:PORT" (port 0:
  /// a free one, printed): each processed frame's skeletons, with the fitted bodies when
  /// fit. Empty: no viewer.
  std::string viewer;
  /// With viewer: the npm folder of three.js (ViewerServerOptions::three_dir).
  std::string viewer_three_dir = viewer::ViewerServerOptions::DefaultThreeDir();
  /// With viewer: ViewerServerOptions::token (required when viewer is off loopback).
  std::string viewer_token;
  /// At the end of a fitting run: how long to wait for the last frame's parts (ms); with
  /// `recorded` and `expect_parts`, at least assembly.stall_ms (every edge sends them).
  double final_parts_wait_ms = 300;
  /// If set, serve the cluster's health (every node's reports from the health topic) as
  /// Prometheus metrics on this address, e.g. "127.0.0.1:9464" (see health_exporter.h).
  /// Empty, or port 0: no endpoint.
  std::string metrics_address;
  /// The token scrapes of metrics_address present (HealthExporter); required off loopback.
  std::string metrics_token;
  /// Stop once frame id expected_frames - 1 (the rig's last) was assembled (-1: run until
  /// idle or stopped). A restarted fusion node thus ends where the rig does.
  int64_t expected_frames = -1;
  /// Stop when no detection arrived for this long after the first one (s); with
  /// `recorded`, at least assembly.stall_ms.
  double idle_timeout_s = 5.0;
  /// Recorded sources (video files, image folders) under flow control: every frame is
  /// taken whole from every live edge however slow detection is (assembly.complete_frames),
  /// and the edges advance on this node's acknowledgements (EdgeNodeOptions::paced). The
  /// fit of frame t then waits for the part samples of every camera that delivered frame t
  /// (with expect_parts), instead of running one frame behind, so that the results do not
  /// depend on timing: the same as `tcap process` on the same input.
  bool recorded = false;
  /// recorded and fit: the edges bootstrap parts and send one part sample per frame.
  bool expect_parts = false;
  /// Live mode: a log line when more than this fraction of the views of the last
  /// `late_window_s` seconds missed the deadline (the edges are slower than the frame rate).
  double late_warning_fraction = 0.5;
  double late_window_s = 5.0;
  /// Check the calibration live (calibration/check, the same checker as `tcap calibration
  /// check`): each processed frame's views against its people. Every camera's residuals of
  /// the newest window and its "moved" flag go into the health report (and so to `tcap
  /// monitor` and the Prometheus metrics), and a log line says when a camera is flagged.
  /// Needs at least 3 cameras; with fewer there is no check.
  bool check_calibration = true;
  CalibrationCheckOptions calibration_check;
  FrameAssemblerOptions assembly;  ///< camera_count is set from the rig
  AssociationOptions association;
  dds::ParticipantOptions dds;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// What a fusion run did.
struct FusionRunSummary {
  int64_t frames = 0;            ///< frames assembled and processed
  int64_t complete_frames = 0;   ///< of those, with every expected camera
  int64_t frames_with_people = 0;  ///< of those, with at least one person
  /// Views of processed frames that missed them (CameraDelivery::missing, summed), and the
  /// views expected (frames x cameras): a high ratio means detection is slower than the
  /// frame rate; such a run says so in its log and summary.
  int64_t views_missing = 0, views_expected = 0;
  int64_t late_warnings = 0;     ///< log lines saying most views were late
  /// Samples rejected before assembly: bad wire data, or a camera other than the one whose
  /// partition the sample came through (dds::CameraPartition).
  int64_t malformed = 0;
  /// Detection samples refused for a frame id far from the rig's (CameraDelivery::out_of_window
  /// summed), and times most cameras agreed the rig's clock jumped (FrameAssembler::clock_jumps).
  int64_t out_of_window = 0, clock_jumps = 0;
  std::vector<CameraDelivery> cameras;
  /// Frame ids of the run never assembled (FrameAccounting: with expected_frames, of 0 ..
  /// expected_frames - 1), and per camera (rig order) the frames of the run without its
  /// view: assembled without it (CameraDelivery::missing) or never assembled.
  int64_t frames_lost = 0;
  std::vector<int64_t> cameras_lost;
  /// Capture time to skeletons published.
  double end_to_end_p50_ms = 0, end_to_end_p90_ms = 0, end_to_end_p99_ms = 0, end_to_end_max_ms = 0;
  /// Association + tracking per frame.
  double processing_p50_ms = 0, processing_p99_ms = 0, processing_max_ms = 0;
  /// Most frames waiting in the assembler at once (seen before each poll): a value that
  /// keeps climbing towards FrameAssemblerOptions::max_pending_frames means fusion falls behind.
  int max_pending_frames = 0;
  int64_t part_samples = 0;      ///< part observation samples received and accepted
  int64_t parts_received = 0;    ///< part observations in them
  int64_t parts_malformed = 0;   ///< part samples rejected, as `malformed`
  int64_t parts_out_of_window = 0;  ///< part samples refused for a frame id far from the rig's
  int64_t parts_after_fit = 0;   ///< observations of frames already fitted (not used)
  int64_t smpl_frames = 0;       ///< SMPL-X frames written (fit)
  int64_t fitted_bodies = 0;     ///< people fitted, summed over frames
  int64_t fit_hand_views = 0;    ///< hand observations the fits used (FittedBody::hand_views summed)
  int64_t fit_face_views = 0;    ///< face observations the fits used
  int64_t fit_failures = 0;      ///< frames whose fit or write failed
  double fit_p50_ms = 0, fit_max_ms = 0;  ///< per frame fit + write
  /// Detection samples accepted with occupancy priors (tau_person_ids set: an edge applied
  /// a mask); the recording does not keep tau, so this is where the wire's tau shows.
  int64_t views_with_tau = 0;
  int64_t masks_published = 0;   ///< visibility masks written (feedback), one per camera and fitted frame
  int64_t vmc_bundles = 0;       ///< VMC bundles sent (vmc), one per fitted person and frame
  int64_t vmc_skipped = 0;       ///< fitted people not streamed: more than VMC's ports
  /// Feedback: tracked joints (wrists, head) the fitted hands and face refined
  /// (FourDAssociator::RefineJoints, carried from the fitted frame by CarryRefinement).
  int64_t joints_refined = 0;
  int64_t masks_dumped = 0;      ///< of those, written as EXR (dump_masks)
  double mask_p50_ms = 0, mask_max_ms = 0;  ///< per frame: posing, rendering, encoding, writing all views
  /// The calibration check's camera states at the end (empty without the check).
  std::vector<CameraCheck> calibration;
};

/// Runs the fusion loop until `expected_frames` frames are done, the edges fall silent for
/// idle_timeout_s, or `stop` becomes true; every frame goes out, in order, within its
/// deadline (live) or once every live edge delivered it (recorded), with whatever views
/// arrived. Frames go through the rig's FusionPipeline. Publishes a health report every
/// second; warnings (most views late) go to std::cerr.
class FusionNode {
 public:
  /// @throws std::invalid_argument on invalid options or an empty rig.
  FusionNode(FusionNodeOptions options, std::vector<Camera> cameras);
  FusionRunSummary Run(const std::atomic<bool>& stop);

 private:
  FusionNodeOptions options_;
  std::vector<Camera> cameras_;
};

}  // namespace tcap
