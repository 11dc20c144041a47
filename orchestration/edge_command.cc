// tcap-edge's command (RunEdgeCommand), apart from the fusion command so that tcap-fusion
// does not link the edge's capture and network stack (OpenCV videoio pulls FFmpeg and
// ~200 libraries, one of which breaks civetweb's /metrics threads).
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <optional>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "edge/camera/camera_detection_source.h"
#include "edge/camera/camera_part_source.h"
#include "edge/capture/offset_frame_source.h"
#include "orchestration/camera_edge_setup.h"
#include "edge/node/edge_node.h"
#include "fusion/feedback/mask_exr.h"
#include "fusion/feedback/mask_message.h"
#include "orchestration/node_commands.h"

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
  SyntheticRigArgs synthetic;
  SyntheticTotalArgs total;
  std::vector<Camera> cameras;
  int index = -1;
};

EdgeRig LoadEdgeRig(const EdgeArgs& args) {
  EdgeRig rig;
  rig.synthetic = args.synthetic;
  rig.synthetic.fps = args.fps;
  rig.total = CompleteTotalArgs(args.total, rig.synthetic, args.fps);
  rig.cameras = NodeRigCameras(rig.total, rig.synthetic, args.calibration);
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    if (rig.cameras[c].name() == args.camera) rig.index = static_cast<int>(c);
  if (rig.index < 0)
    throw UsageError("camera '" + args.camera + "' is not in the rig (" +
                     (rig.synthetic.enabled() || rig.total.enabled() ? "synthetic" : args.calibration) + ")");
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

/// Detections computed beforehand: the synthetic worlds' or a detection folder's.
std::vector<ViewDetections> PrecomputedFrames(const EdgeArgs& args, const EdgeRig& rig,
                                              std::unique_ptr<SyntheticTotalSource>* total_source) {
  if (rig.total.enabled()) {
    *total_source = std::make_unique<SyntheticTotalSource>(rig.total, rig.index);
    return (*total_source)->detections();
  }
  if (rig.synthetic.enabled()) return SyntheticCameraFrames(rig.synthetic, rig.index);
  std::vector<ViewDetections> frames;
  std::vector<FrameDetections> all = LoadDetectionSequence(args.detections, rig.cameras);
  frames.reserve(all.size());
  for (FrameDetections& f : all) frames.push_back(std::move(f[rig.index]));
  return frames;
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
  if (args.use_masks) options.apply_mask = OccupancyApplier(args.dump_masks);
  options.mask_max_age = args.mask_max_age;
  return options;
}

/// tcap-edge --summary: the run's figures as JSON (nothing without --summary).
void WriteEdgeSummary(const EdgeArgs& args, const EdgeRunSummary& s, const CameraPartTracking& tracking) {
  WriteNodeSummary(args.summary, {{"camera", args.camera},
                              {"published", s.published},
                              {"dropped", s.dropped},
                              {"frames_failed", s.frames_failed},
                              {"frames_wrong_size", s.frames_wrong_size},
                              {"detect_p50_ms", s.detect_p50_ms},
                              {"detect_max_ms", s.detect_max_ms},
                              {"publish_p50_ms", s.publish_p50_ms},
                              {"publish_max_ms", s.publish_max_ms},
                              {"skeletons_received", s.skeletons_received},
                              {"masks_received", s.masks_received},
                              {"malformed_masks", s.malformed_masks},
                              {"frames_with_mask", s.frames_with_mask},
                              {"frames_without_mask", s.frames_without_mask},
                              {"malformed_skeletons", s.malformed_skeletons},
                              {"parts_mode", args.parts},
                              {"parts_published", s.parts_published},
                              {"part_samples", s.part_samples},
                              {"frames_bootstrapped", s.frames_bootstrapped},
                              {"late_skeletons", s.late_skeletons},
                              {"bootstrap_p50_ms", s.bootstrap_p50_ms},
                              {"bootstrap_max_ms", s.bootstrap_max_ms},
                              {"skeleton_wait_p50_ms", s.skeleton_wait_p50_ms},
                              {"skeleton_wait_max_ms", s.skeleton_wait_max_ms},
                              {"hand_rois_tracked", tracking.hand_rois_tracked},
                              {"hand_rois_searched", tracking.hand_rois_searched},
                              {"hand_rois_skipped", tracking.hand_rois_skipped},
                              {"faces_tracked", tracking.faces_tracked},
                              {"face_hog_runs", tracking.face_hog_runs},
                              {"paced", args.paced},
                              {"ack_timeouts", s.ack_timeouts},
                              {"frames_skipped", s.frames_skipped},
                              {"ack_wait_p50_ms", s.ack_wait_p50_ms}});
}

/// The lines tcap-edge prints at the end, and its summary JSON.
void ReportEdgeRun(const EdgeArgs& args, const EdgeRunSummary& s, bool from_camera,
                   const CameraPartSource* camera_part_view, std::ostream& out) {
  out << fmt::format("tcap-edge {}: published {} samples, dropped {}, publish p50 {:.3f} ms max {:.3f} ms, "
                     "{} skeleton samples received\n",
                     args.camera, s.published, s.dropped, s.publish_p50_ms, s.publish_max_ms, s.skeletons_received);
  if (from_camera)
    out << fmt::format("tcap-edge {}: detect p50 {:.1f} ms max {:.1f} ms, {} frames failed, {} of the wrong size\n",
                       args.camera, s.detect_p50_ms, s.detect_max_ms, s.frames_failed, s.frames_wrong_size);
  if (args.parts != "off")
    out << fmt::format("tcap-edge {}: parts {}: {} parts in {} frames bootstrapped, {} late skeletons, "
                       "bootstrap p50 {:.3f} ms max {:.3f} ms, skeleton wait p50 {:.3f} ms max {:.3f} ms\n",
                       args.camera, args.parts, s.parts_published, s.frames_bootstrapped, s.late_skeletons,
                       s.bootstrap_p50_ms, s.bootstrap_max_ms, s.skeleton_wait_p50_ms, s.skeleton_wait_max_ms);
  CameraPartTracking tracking;
  if (camera_part_view) {
    tracking = camera_part_view->tracking();
    out << fmt::format("tcap-edge {}: tracking: hand RoIs {} tracked, {} searched, {} not due; faces {} tracked, "
                       "{} HOG searches\n",
                       args.camera, tracking.hand_rois_tracked, tracking.hand_rois_searched,
                       tracking.hand_rois_skipped, tracking.faces_tracked, tracking.face_hog_runs);
  }
  if (args.paced)
    out << fmt::format("tcap-edge {}: paced by fusion: ack wait p50 {:.1f} ms max {:.1f} ms, {} timeouts, {} frames "
                       "skipped\n",
                       args.camera, s.ack_wait_p50_ms, s.ack_wait_max_ms, s.ack_timeouts, s.frames_skipped);
  if (args.use_masks)
    out << fmt::format("tcap-edge {}: masks: {} received, {} malformed, {} frames with priors, {} without\n",
                       args.camera, s.masks_received, s.malformed_masks, s.frames_with_mask, s.frames_without_mask);
  WriteEdgeSummary(args, s, tracking);
}

}  // namespace

int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::optional<PartMode> part_mode = ParsePartMode(args.parts);
    if (!part_mode) throw UsageError("--parts must be off, sync or pipelined, not '" + args.parts + "'");
    const EdgeRig rig = LoadEdgeRig(args);
    const int camera_inputs = CameraInputs(args);
    if (*part_mode != PartMode::kOff && !rig.total.enabled() && camera_inputs == 0)
      throw UsageError("--parts needs a part source: --synthetic-total, or camera input (--video, --images, --device)");
    if (camera_inputs > 1) throw UsageError("give one of --video, --images and --device");
    CameraEdgeSources camera;  // the part source looks at the detection source's frames
    std::unique_ptr<SyntheticTotalSource> total_source;
    std::vector<ViewDetections> frames;
    if (camera_inputs == 1) camera = OpenCameraInput(args, rig, *part_mode, err);
    else frames = PrecomputedFrames(args, rig, &total_source);
    EdgeNodeOptions options = NodeOptions(args, rig.index, *part_mode);
    const CameraPartSource* camera_part_view = camera.parts.get();  // for its tracking counts
    std::unique_ptr<PartSource> part_source;
    if (*part_mode != PartMode::kOff)
      part_source = camera.parts ? std::unique_ptr<PartSource>(std::move(camera.parts)) : std::move(total_source);
    const bool from_camera = camera.detections != nullptr;
    std::unique_ptr<DetectionSource> detection_source = std::move(camera.detections);
    if (!detection_source) detection_source = std::make_unique<RecordedDetections>(std::move(frames));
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
