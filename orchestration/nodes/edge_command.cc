// tcap-edge's command (RunEdgeCommand), apart from the fusion command so that tcap-fusion
// does not link the edge's capture and network stack (OpenCV videoio pulls FFmpeg and
// ~200 libraries, one of which breaks civetweb's /metrics threads).
#include <filesystem>
#include <memory>
#include <optional>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "edge/camera/camera_detection_source.h"
#include "edge/camera/camera_part_source.h"
#include "edge/capture/offset_frame_source.h"
#include "orchestration/nodes/camera_edge_setup.h"
#include "orchestration/nodes/option_checks.h"
#include "edge/node/edge_node.h"
#include "common/occupancy/mask_exr.h"
#include "common/dds/mask_message.h"
#include "orchestration/nodes/node_commands.h"
#include "orchestration/nodes/summary_table.h"

namespace tcap {
namespace {

/// The edge's MaskApplier: the map of each received mask rebuilt once (OccupancyFromMask)
/// and attached to every frame it serves; with `dump_dir`, each new mask written as EXR.
MaskApplier OccupancyApplier(std::string dump_dir) {
  struct Cache {
    std::optional<uint64_t> frame;
    OccupancyMap map;
  };
  auto cache = std::make_shared<Cache>();
  if (!dump_dir.empty()) std::filesystem::create_directories(dump_dir);
  return [cache, dump_dir](const dds::MaskMessage& mask, ViewDetections* view) {
    if (cache->frame != mask.header.frame_id) {
      cache->map = OccupancyFromMask(mask);
      cache->frame = mask.header.frame_id;
      if (!dump_dir.empty())
        WriteMaskExr(MaskExrPath(dump_dir, static_cast<int64_t>(mask.header.frame_id), mask.header.camera_id),
                     cache->map);
    }
    AttachOccupancy(cache->map, view);
  };
}


/// Bad arguments of tcap-edge: the message is printed after "tcap-edge: ", exit 2.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The rig this edge is a camera of, and its index there.
struct EdgeRig {
  const SimulatedRig* simulated = nullptr;  ///< or the calibration file's
  std::vector<Camera> cameras;
  int index = -1;
};

EdgeRig LoadEdgeRig(const EdgeArgs& args, const SimulatedRig* simulated) {
  EdgeRig rig;
  rig.simulated = simulated;
  rig.cameras = simulated ? simulated->cameras : LoadCalibration(args.calibration);
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    if (rig.cameras[c].name() == args.camera) rig.index = static_cast<int>(c);
  if (rig.index < 0)
    throw UsageError("camera '" + args.camera + "' is not in the rig (" +
                     (simulated ? simulated->name : args.calibration) + ")");
  return rig;
}

int CameraInputs(const EdgeArgs& args) { return !args.video.empty() + !args.images.empty() + (args.device >= 0); }

/// The networks over the camera's frames (--video, --images or --device).
CameraEdgeSources OpenCameraInput(const EdgeArgs& args, const EdgeRig& rig, PartMode mode, std::ostream& err) {
  CameraNetworks networks;
  networks.models = args.models;
  networks.body_model = args.body_model;
  networks.body_layout = args.body_layout;
  networks.hand_model = args.hand_model;
  networks.palm_detector = args.palm_detector;
  networks.palm_model = args.palm_model;
  networks.track = args.track;
  networks.search_interval = args.search_interval;
  std::unique_ptr<FrameSource> input = OpenFrameSource(
      !args.video.empty() ? args.video : !args.images.empty() ? args.images : std::to_string(args.device));
  if (args.offset != 0) input = std::make_unique<OffsetFrameSource>(std::move(input), args.offset);
  return OpenCameraEdge(rig.cameras[rig.index], rig.index, std::move(input), networks, mode != PartMode::kOff, err);
}

/// Detections computed beforehand: the simulated rig's (with its part source when `parts`)
/// or a detection folder's.
SimulatedCamera PrecomputedFrames(const EdgeArgs& args, const EdgeRig& rig, bool parts) {
  if (rig.simulated) return rig.simulated->open(rig.index, parts);
  SimulatedCamera camera;
  std::vector<FrameDetections> all = LoadDetectionSequence(args.detections, rig.cameras);
  camera.detections.reserve(all.size());
  for (FrameDetections& f : all) camera.detections.push_back(std::move(f[rig.index]));
  return camera;
}

EdgeNodeOptions NodeOptions(const EdgeArgs& args, int index, PartMode mode) {
  if (!args.dump_masks.empty() && !args.use_masks) throw UsageError("--dump-masks needs --use-masks");
  EdgeNodeOptions options;
  options.camera_index = index;
  options.fps = args.fps;
  options.first_frame = args.first_frame;
  options.last_frame = args.last_frame;
  options.start_wall_ns = args.start_wall_ns;
  options.dds = ParticipantFrom(args.dds);
  options.parts = mode;
  options.skeleton_deadline_ms = args.skeleton_deadline_ms;
  options.paced = args.paced;
  options.ack_timeout_s = args.ack_timeout_s;
  options.max_lag_ms = args.max_lag_ms;
  if (args.use_masks) options.apply_mask = OccupancyApplier(args.dump_masks);
  options.mask_max_age = args.mask_max_age;
  return options;
}

/// The run's figures, line by line (the printed lines and --summary's JSON).
SummaryTable EdgeSummary(const EdgeArgs& args, const EdgeRunSummary& s, bool from_camera,
                         const CameraPartSource* camera_part_view) {
  const CameraPartTracking tracking = camera_part_view ? camera_part_view->tracking() : CameraPartTracking{};
  return {
      {"published", true,
       {{"camera", args.camera}, {"published", s.published}, {"dropped", s.dropped},
        {"publish_p50_ms", s.publish_p50_ms}, {"publish_max_ms", s.publish_max_ms},
        {"skeletons_received", s.skeletons_received}, {"malformed_skeletons", s.malformed_skeletons}}},
      // Always printed: where the frames went (published + lost = offered), so a run that
      // fell behind says how many frames it skipped and why, never a silent "dropped 0".
      {"frames", true,
       {{"frames_offered", s.frames_offered}, {"frames_published", s.published}, {"frames_lost", s.frames_lost},
        {"frames_behind", s.frames_behind}, {"frames_late_start", s.frames_late_start},
        {"frames_refused", s.dropped}}},
      {"detection", from_camera,
       {{"detect_p50_ms", s.detect_p50_ms, 1}, {"detect_max_ms", s.detect_max_ms, 1},
        {"frames_failed", s.frames_failed}, {"frames_wrong_size", s.frames_wrong_size}}},
      {"parts", args.parts != "off",
       {{"parts_mode", args.parts}, {"parts_published", s.parts_published}, {"part_samples", s.part_samples},
        {"frames_bootstrapped", s.frames_bootstrapped}, {"late_skeletons", s.late_skeletons},
        {"bootstrap_p50_ms", s.bootstrap_p50_ms}, {"bootstrap_max_ms", s.bootstrap_max_ms},
        {"skeleton_wait_p50_ms", s.skeleton_wait_p50_ms}, {"skeleton_wait_max_ms", s.skeleton_wait_max_ms}}},
      {"tracking", camera_part_view != nullptr,
       {{"hand_rois_tracked", tracking.hand_rois_tracked}, {"hand_rois_searched", tracking.hand_rois_searched},
        {"hand_rois_skipped", tracking.hand_rois_skipped}, {"faces_tracked", tracking.faces_tracked},
        {"face_hog_runs", tracking.face_hog_runs}}},
      {"paced by fusion", args.paced,
       {{"paced", args.paced}, {"ack_wait_p50_ms", s.ack_wait_p50_ms, 1}, {"ack_wait_max_ms", s.ack_wait_max_ms, 1},
        {"ack_timeouts", s.ack_timeouts}, {"frames_skipped", s.frames_skipped}}},
      {"masks", args.use_masks,
       {{"masks_received", s.masks_received}, {"malformed_masks", s.malformed_masks},
        {"frames_with_mask", s.frames_with_mask}, {"frames_without_mask", s.frames_without_mask}}},
  };
}

/// The lines tcap-edge prints at the end, and its summary JSON (with --summary).
void ReportEdgeRun(const EdgeArgs& args, const EdgeRunSummary& s, bool from_camera,
                   const CameraPartSource* camera_part_view, std::ostream& out) {
  const SummaryTable table = EdgeSummary(args, s, from_camera, camera_part_view);
  PrintSummary(table, "tcap-edge " + args.camera, out);
  WriteNodeSummary(args.summary, SummaryJson(table));
}

}  // namespace

int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err, const SimulatedRig* simulated) {
  try {
    if (!args.summary.empty()) CheckOutputFile(args.summary, "--summary");
    if (!args.dump_masks.empty()) PrepareOutputFolder(args.dump_masks, "--dump-masks");
    const std::optional<PartMode> part_mode = ParsePartMode(args.parts);
    if (!part_mode) throw UsageError("--parts must be off, sync or pipelined, not '" + args.parts + "'");
    const bool parts = *part_mode != PartMode::kOff;
    const EdgeRig rig = LoadEdgeRig(args, simulated);
    const int camera_inputs = CameraInputs(args);
    if (parts && !(simulated && simulated->has_parts) && camera_inputs == 0)
      throw UsageError("--parts needs a part source: camera input (--video, --images, --device), or a simulated "
                       "rig with parts (tcap-edge-sim --synthetic-total)");
    if (camera_inputs > 1) throw UsageError("give one of --video, --images and --device");
    CameraEdgeSources camera;  // the part source looks at the detection source's frames
    SimulatedCamera precomputed;
    if (camera_inputs == 1) camera = OpenCameraInput(args, rig, *part_mode, err);
    else precomputed = PrecomputedFrames(args, rig, parts);
    EdgeNodeOptions options = NodeOptions(args, rig.index, *part_mode);
    const CameraPartSource* camera_part_view = camera.parts.get();  // for its tracking counts
    std::unique_ptr<PartSource> part_source;
    if (parts) part_source = camera.parts ? std::unique_ptr<PartSource>(std::move(camera.parts)) : std::move(precomputed.parts);
    const bool from_camera = camera.detections != nullptr;
    std::unique_ptr<DetectionSource> detection_source = std::move(camera.detections);
    if (!detection_source) detection_source = std::make_unique<RecordedDetections>(std::move(precomputed.detections));
    EdgeNode node(options, rig.cameras[rig.index], std::move(detection_source), std::move(part_source));
    const EdgeRunSummary s = node.Run(StopOnSignals());
    ReportEdgeRun(args, s, from_camera, camera_part_view, out);
    return 0;
  } catch (const std::exception& e) {
    err << "tcap-edge: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
