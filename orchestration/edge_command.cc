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

}  // namespace

int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err) {
  try {
    SyntheticRigArgs synthetic = args.synthetic;
    synthetic.fps = args.fps;
    const std::optional<PartMode> part_mode = ParsePartMode(args.parts);
    if (!part_mode) {
      err << "tcap-edge: --parts must be off, sync or pipelined, not '" << args.parts << "'\n";
      return 2;
    }
    const SyntheticTotalArgs total = CompleteTotalArgs(args.total, synthetic, args.fps);
    std::unique_ptr<SyntheticTotalSource> total_source;
    const int camera_inputs = !args.video.empty() + !args.images.empty() + (args.device >= 0);
    if (*part_mode != PartMode::kOff && !total.enabled() && camera_inputs == 0) {
      err << "tcap-edge: --parts needs a part source: --synthetic-total, or camera input (--video, --images, "
             "--device)\n";
      return 2;
    }
    std::vector<Camera> cameras;
    if (total.enabled()) cameras = SyntheticTotalCameras(total);
    else cameras = synthetic.enabled() ? SyntheticRigCameras(synthetic) : LoadCalibration(args.calibration);
    int index = -1;
    for (size_t c = 0; c < cameras.size(); ++c)
      if (cameras[c].name() == args.camera) index = static_cast<int>(c);
    if (index < 0) {
      err << "tcap-edge: camera '" << args.camera << "' is not in the rig ("
          << (synthetic.enabled() || total.enabled() ? "synthetic" : args.calibration) << ")\n";
      return 2;
    }
    if (camera_inputs > 1) {
      err << "tcap-edge: give one of --video, --images and --device\n";
      return 2;
    }
    std::unique_ptr<DetectionSource> detection_source;
    std::unique_ptr<CameraPartSource> camera_parts;  // looks at detection_source's frames
    if (camera_inputs == 1) {
      CameraNetworks networks;
      networks.models = args.models;
      networks.body_model = args.body_model;
      networks.body_layout = args.body_layout;
      networks.hand_model = args.hand_model;
      networks.palm_detector = args.palm_detector;
      networks.palm_model = args.palm_model;
      networks.track = args.track;
      networks.search_interval = args.search_interval;
      std::unique_ptr<FrameSource> input =
          OpenFrameSource(!args.video.empty() ? args.video : !args.images.empty() ? args.images
                                                                                 : std::to_string(args.device));
      if (args.offset != 0) input = std::make_unique<OffsetFrameSource>(std::move(input), args.offset);
      CameraEdgeSources sources =
          OpenCameraEdge(cameras[index], index, std::move(input), networks, *part_mode != PartMode::kOff, err);
      detection_source = std::move(sources.detections);
      camera_parts = std::move(sources.parts);
    }
    std::vector<ViewDetections> frames;
    if (detection_source) {
      // Detected frame by frame as the node publishes.
    } else if (total.enabled()) {
      total_source = std::make_unique<SyntheticTotalSource>(total, index);
      frames = total_source->detections();
    } else if (synthetic.enabled()) {
      frames = SyntheticCameraFrames(synthetic, index);
    } else {
      std::vector<FrameDetections> all = LoadDetectionSequence(args.detections, cameras);
      frames.reserve(all.size());
      for (FrameDetections& f : all) frames.push_back(std::move(f[index]));
    }
    EdgeNodeOptions options;
    options.camera_index = index;
    options.fps = args.fps;
    options.first_frame = args.first_frame;
    options.last_frame = args.last_frame;
    options.start_wall_ns = args.start_wall_ns;
    options.dds = ParticipantFrom(args.dds);
    options.parts = *part_mode;
    options.skeleton_deadline_ms = args.skeleton_deadline_ms;
    options.paced = args.paced;
    options.ack_timeout_s = args.ack_timeout_s;
    if (!args.dump_masks.empty() && !args.use_masks) {
      err << "tcap-edge: --dump-masks needs --use-masks\n";
      return 2;
    }
    if (args.use_masks) options.apply_mask = OccupancyApplier(args.dump_masks);
    options.mask_max_age = args.mask_max_age;
    std::unique_ptr<PartSource> part_source;
    const CameraPartSource* camera_part_view = camera_parts.get();  // for its tracking counts
    if (*part_mode != PartMode::kOff)
      part_source = camera_parts ? std::unique_ptr<PartSource>(std::move(camera_parts)) : std::move(total_source);
    const bool from_camera = detection_source != nullptr;
    if (!detection_source) detection_source = std::make_unique<RecordedDetections>(std::move(frames));
    EdgeNode node(options, cameras[index], std::move(detection_source), std::move(part_source));
    const EdgeRunSummary s = node.Run(StopOnSignals());
    out << fmt::format("tcap-edge {}: published {} samples, dropped {}, publish p50 {:.3f} ms max {:.3f} ms, "
                       "{} skeleton samples received\n",
                       args.camera, s.published, s.dropped, s.publish_p50_ms, s.publish_max_ms, s.skeletons_received);
    if (from_camera)
      out << fmt::format("tcap-edge {}: detect p50 {:.1f} ms max {:.1f} ms, {} frames failed, {} of the wrong size\n",
                         args.camera, s.detect_p50_ms, s.detect_max_ms, s.frames_failed, s.frames_wrong_size);
    if (*part_mode != PartMode::kOff)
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
    return 0;
  } catch (const std::exception& e) {
    err << "tcap-edge: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
