#include "orchestration/node_commands.h"

#include <atomic>
#include <csignal>
#include <fmt/format.h>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "edge/node/edge_node.h"
#include "fusion/node/fusion_node.h"

namespace tcap {
namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop = true; }

/// SIGINT/SIGTERM end the run cleanly: the node finishes its frame and flushes.
void InstallSignalHandlers() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

}  // namespace

int RunEdgeCommand(const EdgeArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<Camera> cameras = LoadCalibration(args.calibration);
    int index = -1;
    for (size_t c = 0; c < cameras.size(); ++c)
      if (cameras[c].name() == args.camera) index = static_cast<int>(c);
    if (index < 0) {
      err << "tcap-edge: camera '" << args.camera << "' is not in " << args.calibration << "\n";
      return 2;
    }
    std::vector<FrameDetections> all = LoadDetectionSequence(args.detections, cameras);
    std::vector<ViewDetections> frames;
    frames.reserve(all.size());
    for (FrameDetections& f : all) frames.push_back(std::move(f[index]));
    EdgeNodeOptions options;
    options.camera_index = index;
    options.fps = args.fps;
    options.first_frame = args.first_frame;
    options.last_frame = args.last_frame;
    options.start_wall_ns = args.start_wall_ns;
    options.dds = ParticipantFrom(args.dds);
    InstallSignalHandlers();
    EdgeNode node(options, cameras[index], std::move(frames));
    const EdgeRunSummary s = node.Run(g_stop);
    out << fmt::format("tcap-edge {}: published {} samples, dropped {}, publish p50 {:.3f} ms max {:.3f} ms, "
                       "{} skeleton samples received\n",
                       args.camera, s.published, s.dropped, s.publish_p50_ms, s.publish_max_ms, s.skeletons_received);
    return 0;
  } catch (const std::exception& e) {
    err << "tcap-edge: " << e.what() << "\n";
    return 2;
  }
}

int RunFusionCommand(const FusionArgs& args, std::ostream& out, std::ostream& err) {
  try {
    std::vector<Camera> cameras = LoadCalibration(args.calibration);
    FusionNodeOptions options;
    options.out = args.out;
    options.record = args.record;
    options.metrics_address = args.metrics;
    options.expected_frames = args.frames;
    options.idle_timeout_s = args.idle_timeout_s;
    options.assembly.deadline_ms = args.deadline_ms;
    options.association.frame_rate_hz = args.fps;
    options.dds = ParticipantFrom(args.dds);
    InstallSignalHandlers();
    FusionNode node(options, cameras);
    const FusionRunSummary s = node.Run(g_stop);
    out << fmt::format("tcap-fusion: {} frames ({} complete), {} malformed samples, processing p50 {:.3f} ms "
                       "max {:.3f} ms, capture-to-skeletons p50 {:.3f} ms p99 {:.3f} ms\n",
                       s.frames, s.complete_frames, s.malformed, s.processing_p50_ms, s.processing_max_ms,
                       s.end_to_end_p50_ms, s.end_to_end_p99_ms);
    out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>9}\n", "camera", "received", "late", "missing", "rejected");
    for (size_t c = 0; c < s.cameras.size(); ++c)
      out << fmt::format("{:<10} {:>9} {:>7} {:>8} {:>9}\n", cameras[c].name(), s.cameras[c].received,
                         s.cameras[c].late, s.cameras[c].missing, s.cameras[c].rejected);
    return 0;
  } catch (const std::exception& e) {
    err << "tcap-fusion: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
