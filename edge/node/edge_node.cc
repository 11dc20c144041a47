#include "edge/node/edge_node.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "common/dds/convert.h"
#include "common/dds/topics.h"
#include "common/metrics/latency.h"

namespace tcap {

void EdgeNodeOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("EdgeNodeOptions: ") + what);
  };
  require(camera_index >= 0, "camera_index must be >= 0");
  require(fps > 0, "fps must be > 0");
  require(first_frame >= 0, "first_frame must be >= 0");
  require(wait_for_fusion_s >= 0 && linger_s >= 0, "wait_for_fusion_s and linger_s must be >= 0");
}

EdgeNode::EdgeNode(EdgeNodeOptions options, Camera camera, std::vector<ViewDetections> frames)
    : options_(std::move(options)), camera_(std::move(camera)), frames_(std::move(frames)) {
  options_.Validate();
  if (options_.node_id.empty()) options_.node_id = "edge-" + camera_.name();
}

EdgeRunSummary EdgeNode::Run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  EdgeRunSummary summary;
  dds::Participant participant(options_.dds);
  dds::Topic<tcap_CameraCalibration> calibration_topic(participant);
  dds::Topic<tcap_BodyDetections> detections_topic(participant);
  dds::Topic<tcap_Skeletons> skeletons_topic(participant);
  dds::Topic<tcap_NodeHealth> health_topic(participant);
  dds::Writer<tcap_CameraCalibration> calibration_writer(participant, calibration_topic);
  dds::Writer<tcap_BodyDetections> detections_writer(participant, detections_topic);
  dds::Writer<tcap_NodeHealth> health_writer(participant, health_topic);
  dds::Reader<tcap_Skeletons> skeletons_reader(participant, skeletons_topic);
  dds::Topic<tcap_VisibilityMask> masks_topic(participant);
  dds::Reader<tcap_VisibilityMask> masks_reader(participant, masks_topic);
  // Skeletons and this camera's masks come back from fusion; the RoI and occupancy stages
  // (issues 5 and 6) will use them, for now they are received and counted.
  auto take_feedback = [&] {
    summary.skeletons_received +=
        static_cast<int64_t>(skeletons_reader.Take([](const tcap_Skeletons&, const dds_sample_info_t&) {}));
    masks_reader.Take([&](const tcap_VisibilityMask& mask, const dds_sample_info_t&) {
      if (mask.header.camera_id == options_.camera_index) ++summary.masks_received;
    });
  };

  dds::Header header;
  header.camera_id = options_.camera_index;
  header.node_id = options_.node_id;
  header.capture_time_ns = dds::WallClockNs();
  auto calibration = dds::ToWire(camera_, header);
  calibration_writer.WriteStamped(*calibration);
  detections_writer.WaitForReaders(1, std::chrono::milliseconds(static_cast<int64_t>(options_.wait_for_fusion_s * 1000)));

  const int last = options_.last_frame < 0 ? static_cast<int>(frames_.size()) - 1
                                           : std::min(options_.last_frame, static_cast<int>(frames_.size()) - 1);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options_.fps));
  const int64_t period_ns = static_cast<int64_t>(1e9 / options_.fps);
  const int64_t now_ns = dds::WallClockNs();
  int64_t start_ns = now_ns;
  int first = options_.first_frame;
  if (options_.start_wall_ns > 0) {
    start_ns = options_.start_wall_ns;
    if (start_ns < now_ns) {
      // Joining a running rig (a restarted edge): the frames already due are gone, as they
      // would be for a live camera; carry on with the next one on the rig's schedule.
      const int64_t due = (now_ns - start_ns + period_ns - 1) / period_ns;
      first += static_cast<int>(due);
      start_ns += due * period_ns;
    }
  }
  // The schedule is anchored to the wall-clock start itself, not to when this thread woke
  // up, so publishing never lags the capture stamps by the sleep's own delay.
  const auto start = Clock::now() + std::chrono::nanoseconds(start_ns - now_ns);
  std::this_thread::sleep_until(start);
  LatencyWindow publish(1000);
  auto next_health = start + std::chrono::seconds(1);
  auto report_health = [&](uint64_t frame_id) {
    dds::HealthReport report;
    report.node_id = options_.node_id;
    report.role = "edge";
    report.last_frame_id = frame_id;
    report.frames = static_cast<uint64_t>(summary.published);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    report.fps = elapsed > 0 ? summary.published / elapsed : 0;
    const LatencySummary s = publish.Summary();
    report.stages.push_back({"publish", s.p50, s.p90, s.p99, s.max, static_cast<uint32_t>(s.count)});
    report.dropped = static_cast<uint64_t>(summary.dropped);
    report.counters.push_back({"skeletons_received", static_cast<uint64_t>(summary.skeletons_received)});
    report.counters.push_back({"masks_received", static_cast<uint64_t>(summary.masks_received)});
    auto wire = dds::ToWire(report);
    health_writer.WriteStamped(*wire);
  };

  for (int f = first; f <= last && !stop; ++f) {
    const int k = f - first;
    std::this_thread::sleep_until(start + k * period);
    const auto t0 = Clock::now();
    dds::DetectionsMessage message;
    message.header = header;
    message.header.frame_id = static_cast<uint64_t>(f);
    message.header.capture_time_ns = start_ns + k * period_ns;
    message.view = frames_[f];
    auto wire = dds::ToWire(message);
    if (detections_writer.WriteStamped(*wire)) ++summary.published;
    else ++summary.dropped;
    publish.Add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    take_feedback();
    if (Clock::now() >= next_health) {
      report_health(static_cast<uint64_t>(f));
      next_health += std::chrono::seconds(1);
    }
  }
  report_health(static_cast<uint64_t>(std::max(last, 0)));
  detections_writer.WaitForAcks(std::chrono::milliseconds(static_cast<int64_t>(options_.linger_s * 1000)));
  take_feedback();
  const LatencySummary s = publish.Summary();
  summary.publish_p50_ms = s.p50;
  summary.publish_max_ms = s.max;
  return summary;
}

}  // namespace tcap
