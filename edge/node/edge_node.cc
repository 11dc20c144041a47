#include "edge/node/edge_node.h"

#include <chrono>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/body_model/builtin_model.h"
#include "common/dds/convert.h"
#include "common/dds/error.h"
#include "common/dds/topics.h"
#include "common/dds/waitset.h"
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
  require(skeleton_deadline_ms >= 0, "skeleton_deadline_ms must be >= 0");
  require(association_max_pixels > 0, "association_max_pixels must be > 0");
  require(mask_max_age >= 1, "mask_max_age must be >= 1");
  bootstrap.Validate();
}

EdgeNode::EdgeNode(EdgeNodeOptions options, Camera camera, std::vector<ViewDetections> frames,
                   std::unique_ptr<PartSource> parts)
    : EdgeNode(std::move(options), std::move(camera), std::make_unique<RecordedDetections>(std::move(frames)),
               std::move(parts)) {}

EdgeNode::EdgeNode(EdgeNodeOptions options, Camera camera, std::unique_ptr<DetectionSource> detections,
                   std::unique_ptr<PartSource> parts)
    : options_(std::move(options)), camera_(std::move(camera)), detections_(std::move(detections)),
      parts_(std::move(parts)) {
  options_.Validate();
  if (!detections_) throw std::invalid_argument("EdgeNode: no detection source");
  if (options_.parts != PartMode::kOff && !parts_)
    throw std::invalid_argument("EdgeNode: part mode " + std::string(PartModeName(options_.parts)) +
                                " needs a part source");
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
  dds::Topic<tcap_PartObservations> parts_topic(participant);
  dds::Writer<tcap_PartObservations> parts_writer(participant, parts_topic);
  dds::ReadCondition skeletons_ready(skeletons_reader);
  dds::WaitSet skeletons_waitset(participant);
  skeletons_waitset.Attach(skeletons_ready, 1);
  const bool bootstrapping = options_.parts != PartMode::kOff;
  std::optional<PartBootstrapper> bootstrapper;
  if (bootstrapping)
    bootstrapper.emplace(options_.hand_model ? *options_.hand_model : BuiltinBodyModel(), options_.bootstrap);
  // Skeletons come back from fusion: kept by frame for the part stage (the last few frames
  // only). This camera's latest mask is kept for the occupancy priors (apply_mask).
  SkeletonHistory skeletons;
  std::optional<dds::MaskMessage> latest_mask;
  auto take_feedback = [&] {
    const size_t taken = skeletons_reader.Take([&](const tcap_Skeletons& sample, const dds_sample_info_t&) {
      if (!bootstrapping) return;
      try {
        dds::SkeletonsMessage message = dds::FromWire(sample);
        skeletons[static_cast<int64_t>(message.header.frame_id)] = std::move(message.persons);
      } catch (const dds::MalformedSample&) {
        ++summary.malformed_skeletons;
      }
    });
    summary.skeletons_received += static_cast<int64_t>(taken);
    masks_reader.Take([&](const tcap_VisibilityMask& mask, const dds_sample_info_t&) {
      if (mask.header.camera_id != options_.camera_index) return;
      ++summary.masks_received;
      if (!options_.apply_mask) return;
      try {
        dds::MaskMessage message = dds::FromWire(mask);
        if (!latest_mask || message.header.frame_id >= latest_mask->header.frame_id) latest_mask = std::move(message);
      } catch (const dds::MalformedSample&) {
        ++summary.malformed_masks;
      }
    });
  };

  dds::Header header;
  header.camera_id = options_.camera_index;
  header.node_id = options_.node_id;
  header.capture_time_ns = dds::WallClockNs();
  auto calibration = dds::ToWire(camera_, header);
  calibration_writer.WriteStamped(*calibration);
  detections_writer.WaitForReaders(1, std::chrono::milliseconds(static_cast<int64_t>(options_.wait_for_fusion_s * 1000)));

  // A live source (no frame count) runs until stopped or last_frame.
  const std::optional<int> count = detections_->FrameCount();
  const int source_last = count ? *count - 1 : std::numeric_limits<int>::max();
  const int last = options_.last_frame < 0 ? source_last : std::min(options_.last_frame, source_last);
  // The part stage associates skeletons with the detections of earlier frames.
  DetectionHistory detected;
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
  LatencyWindow publish(1000), detect_latency(1000), bootstrap_latency(1000), skeleton_wait(1000);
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
    const LatencySummary d = detect_latency.Summary();
    report.stages.push_back({"detect", d.p50, d.p90, d.p99, d.max, static_cast<uint32_t>(d.count)});
    const DetectionSkips skips = detections_->skips();
    if (skips.failed + skips.wrong_size > 0) {
      report.counters.push_back({"frames_failed", static_cast<uint64_t>(skips.failed)});
      report.counters.push_back({"frames_wrong_size", static_cast<uint64_t>(skips.wrong_size)});
    }
    if (bootstrapping) {
      for (const auto& [name, window] :
           {std::pair{"bootstrap", &bootstrap_latency}, std::pair{"skeleton_wait", &skeleton_wait}}) {
        const LatencySummary w = window->Summary();
        if (w.count > 0) report.stages.push_back({name, w.p50, w.p90, w.p99, w.max, static_cast<uint32_t>(w.count)});
      }
      report.counters.push_back({"parts_published", static_cast<uint64_t>(summary.parts_published)});
      report.counters.push_back({"frames_bootstrapped", static_cast<uint64_t>(summary.frames_bootstrapped)});
      report.counters.push_back({"late_skeletons", static_cast<uint64_t>(summary.late_skeletons)});
    }
    report.dropped = static_cast<uint64_t>(summary.dropped);
    report.counters.push_back({"skeletons_received", static_cast<uint64_t>(summary.skeletons_received)});
    report.counters.push_back({"masks_received", static_cast<uint64_t>(summary.masks_received)});
    if (options_.apply_mask)
      report.counters.push_back({"frames_without_mask", static_cast<uint64_t>(summary.frames_without_mask)});
    auto wire = dds::ToWire(report);
    health_writer.WriteStamped(*wire);
  };

  // The part stage of frame f, right after its detections went out (see PartMode).
  auto bootstrap_frame = [&](int f, const dds::Header& frame_header, Clock::time_point published) {
    if (options_.parts == PartMode::kSynchronous) {
      const auto deadline = published + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double, std::milli>(options_.skeleton_deadline_ms));
      while (!skeletons.count(f) && !stop) {
        const auto now = Clock::now();
        if (now >= deadline) break;
        skeletons_waitset.Wait(std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now));
        take_feedback();
      }
      skeleton_wait.Add(std::chrono::duration<double, std::milli>(Clock::now() - published).count());
    }
    // Only frames f - 2 (pipelined) and later are needed from here on: older skeletons and
    // detections go (a live camera would otherwise keep them all).
    skeletons.erase(skeletons.begin(), skeletons.lower_bound(static_cast<int64_t>(f) - 2));
    detected.erase(detected.begin(), detected.lower_bound(static_cast<int64_t>(f) - 2));
    const auto t0 = Clock::now();
    const auto people =
        EdgePeopleForFrame(options_.parts, camera_, f, skeletons, detected, options_.association_max_pixels);
    if (!people) {
      ++summary.late_skeletons;
      return;
    }
    dds::PartObservationsMessage message;
    message.header = frame_header;
    message.parts = BootstrapEdgeFrame(*bootstrapper, camera_, options_.camera_index, f, *people, *parts_);
    auto wire = dds::ToWire(message);
    if (parts_writer.WriteStamped(*wire)) {
      ++summary.part_samples;
      summary.parts_published += static_cast<int64_t>(message.parts.size());
    } else {
      ++summary.dropped;
    }
    ++summary.frames_bootstrapped;
    bootstrap_latency.Add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  };

  int last_read = first;
  for (int f = first; f <= last && !stop; ++f) {
    const int k = f - first;
    last_read = f;
    std::this_thread::sleep_until(start + k * period);
    const auto detect_start = Clock::now();
    std::optional<ViewDetections> view = detections_->Detect(f);
    if (!view) continue;  // counted by the source (skips), said on its log
    const auto t0 = Clock::now();
    detect_latency.Add(std::chrono::duration<double, std::milli>(t0 - detect_start).count());
    if (bootstrapping) {
      detected[f] = *view;
    }
    dds::DetectionsMessage message;
    message.header = header;
    message.header.frame_id = static_cast<uint64_t>(f);
    message.header.capture_time_ns = start_ns + k * period_ns;
    message.layout = detections_->layout().name;
    message.view = *view;
    if (options_.apply_mask) {
      // Whatever arrived so far; a missing or stale mask never holds the frame back.
      take_feedback();
      const bool fresh = latest_mask && static_cast<int64_t>(latest_mask->header.frame_id) < f &&
                         static_cast<int64_t>(latest_mask->header.frame_id) >= f - options_.mask_max_age;
      bool applied = false;
      if (fresh) {
        try {
          options_.apply_mask(*latest_mask, &message.view);
          applied = true;
        } catch (const std::exception&) {
          // A mask the applier cannot use (or a failed dump): this frame goes out without
          // priors, as detected (the applier may have touched the copy).
          message.view = *view;
          ++summary.malformed_masks;
          latest_mask.reset();
        }
      }
      ++(applied ? summary.frames_with_mask : summary.frames_without_mask);
    }
    auto wire = dds::ToWire(message);
    if (detections_writer.WriteStamped(*wire)) ++summary.published;
    else ++summary.dropped;
    const auto published = Clock::now();
    publish.Add(std::chrono::duration<double, std::milli>(published - t0).count());
    take_feedback();
    if (bootstrapping) bootstrap_frame(f, message.header, published);
    if (Clock::now() >= next_health) {
      report_health(static_cast<uint64_t>(f));
      next_health += std::chrono::seconds(1);
    }
  }
  report_health(static_cast<uint64_t>(last_read));
  detections_writer.WaitForAcks(std::chrono::milliseconds(static_cast<int64_t>(options_.linger_s * 1000)));
  if (bootstrapping) parts_writer.WaitForAcks(std::chrono::milliseconds(static_cast<int64_t>(options_.linger_s * 1000)));
  take_feedback();
  const LatencySummary s = publish.Summary();
  summary.publish_p50_ms = s.p50;
  summary.publish_max_ms = s.max;
  const LatencySummary d = detect_latency.Summary();
  summary.detect_p50_ms = d.p50;
  summary.detect_max_ms = d.max;
  summary.frames_failed = detections_->skips().failed;
  summary.frames_wrong_size = detections_->skips().wrong_size;
  const LatencySummary b = bootstrap_latency.Summary();
  summary.bootstrap_p50_ms = b.p50;
  summary.bootstrap_max_ms = b.max;
  const LatencySummary w = skeleton_wait.Summary();
  summary.skeleton_wait_p50_ms = w.p50;
  summary.skeleton_wait_max_ms = w.max;
  return summary;
}

}  // namespace tcap
