#include "edge/node/edge_node.h"

#include <chrono>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/dds/convert.h"
#include "common/dds/error.h"
#include "common/dds/topics.h"
#include "common/dds/waitset.h"
#include "common/metrics/latency.h"
#include "common/metrics/stopwatch.h"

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
  require(ack_timeout_s > 0, "ack_timeout_s must be > 0");
  require(max_lag_ms >= 0, "max_lag_ms must be >= 0");
  bootstrap.Validate();
}

namespace {

/// How far ahead of this edge's newest frame a mask may be (fusion fits frames a late
/// camera missed, a deadline ahead of it; 300 frames is 10 s at 30 Hz).
constexpr int64_t kMaskFramesAhead = 300;

EdgePipelineOptions PipelineOptions(const EdgeNodeOptions& options) {
  options.Validate();
  EdgePipelineOptions p;
  p.camera_index = options.camera_index;
  p.parts = options.parts;
  p.association_max_pixels = options.association_max_pixels;
  p.bootstrap = options.bootstrap;
  p.hand_model = options.hand_model;
  return p;
}

}  // namespace

EdgeNode::EdgeNode(EdgeNodeOptions options, Camera camera, std::vector<ViewDetections> frames,
                   std::unique_ptr<PartSource> parts)
    : EdgeNode(std::move(options), std::move(camera), std::make_unique<RecordedDetections>(std::move(frames)),
               std::move(parts)) {}

EdgeNode::EdgeNode(EdgeNodeOptions options, Camera camera, std::unique_ptr<DetectionSource> detections,
                   std::unique_ptr<PartSource> parts)
    : options_(std::move(options)),
      pipeline_(PipelineOptions(options_), std::move(camera), std::move(detections), std::move(parts)) {
  if (options_.node_id.empty()) options_.node_id = "edge-" + pipeline_.camera().name();
}

namespace {

using Clock = std::chrono::steady_clock;


/// The node's DDS endpoints: what is this camera's in its partition (dds::CameraPartition),
/// the rest in the default one.
struct EdgeEndpoints {
  EdgeEndpoints(const dds::ParticipantOptions& options, const std::string& camera, bool paced)
      : participant(options),
        calibration_topic(participant),
        detections_topic(participant),
        skeletons_topic(participant),
        health_topic(participant),
        masks_topic(participant),
        parts_topic(participant),
        calibration_writer(participant, calibration_topic, dds::CameraQos<tcap_CameraCalibration>(camera)),
        detections_writer(participant, detections_topic, dds::CameraQos<tcap_BodyDetections>(camera)),
        health_writer(participant, health_topic),
        skeletons_reader(participant, skeletons_topic),
        masks_reader(participant, masks_topic, dds::CameraQos<tcap_VisibilityMask>(camera)),
        parts_writer(participant, parts_topic, dds::CameraQos<tcap_PartObservations>(camera)),
        feedback_ready(skeletons_reader),
        masks_ready(masks_reader),
        waitset(participant) {
    waitset.Attach(feedback_ready, 1);
    waitset.Attach(masks_ready, 2);
    if (paced) health_reader.emplace(participant, health_topic);
  }
  dds::Participant participant;
  dds::Topic<tcap_CameraCalibration> calibration_topic;
  dds::Topic<tcap_BodyDetections> detections_topic;
  dds::Topic<tcap_Skeletons> skeletons_topic;
  dds::Topic<tcap_NodeHealth> health_topic;
  dds::Topic<tcap_VisibilityMask> masks_topic;
  dds::Topic<tcap_PartObservations> parts_topic;
  dds::Writer<tcap_CameraCalibration> calibration_writer;
  dds::Writer<tcap_BodyDetections> detections_writer;
  dds::Writer<tcap_NodeHealth> health_writer;
  dds::Reader<tcap_Skeletons> skeletons_reader;
  dds::Reader<tcap_VisibilityMask> masks_reader;
  dds::Writer<tcap_PartObservations> parts_writer;
  /// Paced only: where a restarted edge learns fusion's progress (SkipWhatFusionAssembled).
  std::optional<dds::Reader<tcap_NodeHealth>> health_reader;
  dds::ReadCondition feedback_ready, masks_ready;
  dds::WaitSet waitset;
};

/// One run of the node: the loop's state and its steps.
class EdgeLoop {
 public:
  EdgeLoop(const EdgeNodeOptions& options, EdgePipeline& pipeline, const std::atomic<bool>& stop)
      : options_(options),
        pipeline_(pipeline),
        stop_(stop),
        dds_(options.dds, pipeline.camera().name(), options.paced) {}
  EdgeRunSummary Run();

 private:
  void Start();
  void SkipWhatFusionAssembled();
  void TakeFeedback();
  /// Waits (bounded) until `ready` holds, taking feedback; false on timeout or stop.
  template <class Ready>
  bool WaitFor(Ready ready, Clock::time_point until);
  bool WaitForAck(int frame);
  void ApplyMask(int frame, dds::DetectionsMessage* message, const ViewDetections& view);
  void PublishDetections(int frame, const ViewDetections& view);
  void BootstrapFrame(int frame);
  /// Not paced: the frame to read instead of `frame`: the newest one due (counting those
  /// skipped, capped at last_) once the edge lags more than max_lag_ms, else `frame`.
  int64_t SkipToNewestDue(int64_t frame);
  /// Not paced, at the end: counts the frames after reached_ that were due and never read.
  void CountUnreachedFrames();
  /// Sets frames_offered and frames_lost from the counts so far.
  void CountFrames();
  void ReportHealth(uint64_t frame_id);
  void Finish();

  const EdgeNodeOptions& options_;
  EdgePipeline& pipeline_;
  const std::atomic<bool>& stop_;
  EdgeEndpoints dds_;
  EdgeRunSummary summary_;
  dds::Header header_;
  std::optional<dds::MaskMessage> latest_mask_;
  int64_t latest_skeletons_ = -1;  ///< newest frame fusion published skeletons for
  int64_t first_ = 0, last_ = 0;
  int64_t reached_ = -1;  ///< the last frame read, or counted as skipped
  int64_t start_ns_ = 0, period_ns_ = 0;
  int64_t read_ns_ = 0;  ///< wall clock when the current frame was read
  Clock::time_point start_;
  Clock::duration period_{};
  Clock::time_point next_health_;
  dds::Header frame_header_;  ///< of the frame last published
  Clock::time_point published_;
  LatencyWindow publish_{1000}, detect_{1000}, bootstrap_{1000}, skeleton_wait_{1000}, ack_wait_{1000};
};

void EdgeLoop::TakeFeedback() {
  const size_t taken = dds_.skeletons_reader.Take([&](const tcap_Skeletons& sample, const dds_sample_info_t&) {
    try {
      dds::SkeletonsMessage message = dds::FromWire(sample);
      const int64_t frame = static_cast<int64_t>(message.header.frame_id);
      // Fusion never gets past the source's end: a later id is corrupt or forged, and
      // taking it would make a paced edge skip every frame it has left.
      if (frame > last_) throw dds::MalformedSample("skeletons of frame " + std::to_string(frame) + " beyond the last");
      latest_skeletons_ = std::max(latest_skeletons_, frame);
      pipeline_.AddSkeletons(frame, std::move(message.persons));
    } catch (const dds::MalformedSample&) {
      ++summary_.malformed_skeletons;
    }
  });
  summary_.skeletons_received += static_cast<int64_t>(taken);
  dds_.masks_reader.Take([&](const tcap_VisibilityMask& mask, const dds_sample_info_t&) {
    // Only this camera's partition reaches the reader: a mask claiming another camera is forged.
    if (mask.header.camera_id != options_.camera_index) {
      ++summary_.malformed_masks;
      return;
    }
    ++summary_.masks_received;
    if (!options_.apply_mask) return;
    try {
      dds::MaskMessage message = dds::FromWire(mask);
      // A mask far ahead of this edge would stay "latest" for good and block every real one.
      const int64_t frame = static_cast<int64_t>(message.header.frame_id);
      if (frame > last_ || frame > static_cast<int64_t>(frame_header_.frame_id) + kMaskFramesAhead)
        throw dds::MalformedSample("mask of frame " + std::to_string(frame) + " far ahead of this edge");
      if (!latest_mask_ || message.header.frame_id >= latest_mask_->header.frame_id) latest_mask_ = std::move(message);
    } catch (const dds::MalformedSample&) {
      ++summary_.malformed_masks;
    }
  });
}

template <class Ready>
bool EdgeLoop::WaitFor(Ready ready, Clock::time_point until) {
  TakeFeedback();
  while (!ready()) {
    const auto now = Clock::now();
    if (stop_ || now >= until) return false;
    dds_.waitset.Wait(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::min<Clock::duration>(until - now, std::chrono::milliseconds(100))));
    TakeFeedback();
  }
  return true;
}

void EdgeLoop::Start() {
  header_.camera_id = options_.camera_index;
  header_.node_id = options_.node_id;
  header_.capture_time_ns = dds::WallClockNs();
  auto calibration = dds::ToWire(pipeline_.camera(), header_);
  dds_.calibration_writer.WriteStamped(*calibration);
  dds_.detections_writer.WaitForReaders(
      1, std::chrono::milliseconds(static_cast<int64_t>(options_.wait_for_fusion_s * 1000)));
  // A live source (no frame count) runs until stopped or last_frame.
  const std::optional<int> count = pipeline_.FrameCount();
  const int64_t source_last = count ? *count - 1 : std::numeric_limits<int>::max();
  last_ = options_.last_frame < 0 ? source_last : std::min<int64_t>(options_.last_frame, source_last);
  period_ = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options_.fps));
  period_ns_ = static_cast<int64_t>(1e9 / options_.fps);
  const int64_t now_ns = dds::WallClockNs();
  start_ns_ = now_ns;
  first_ = options_.first_frame;
  if (options_.start_wall_ns > 0 && !options_.paced) {
    start_ns_ = options_.start_wall_ns;
    if (start_ns_ < now_ns) {
      // Joining a running rig (a restarted edge): the frames already due are gone, as they
      // would be for a live camera; carry on with the next one on the rig's schedule.
      const int64_t due = (now_ns - start_ns_ + period_ns_ - 1) / period_ns_;
      summary_.frames_late_start += std::min(due, std::max<int64_t>(0, last_ - first_ + 1));
      first_ += due;
      start_ns_ += due * period_ns_;
    }
  }
  // The schedule is anchored to the wall-clock start itself, not to when this thread woke
  // up, so publishing never lags the capture stamps by the sleep's own delay.
  start_ = Clock::now() + std::chrono::nanoseconds(start_ns_ - now_ns);
  std::this_thread::sleep_until(start_);
  if (options_.paced) SkipWhatFusionAssembled();
  next_health_ = start_ + std::chrono::seconds(1);
}

// A paced edge that (re)starts while fusion is mid-run would otherwise read its input from
// the first frame up to the one fusion waits for, all of them too late to use: fusion's
// 1 Hz health report says which frame it assembled last.
void EdgeLoop::SkipWhatFusionAssembled() {
  std::optional<dds::HealthReport> fusion;
  const auto until = Clock::now() + std::chrono::milliseconds(1500);
  while (!fusion && Clock::now() < until && !stop_) {
    dds_.health_reader->Take([&](const tcap_NodeHealth& sample, const dds_sample_info_t&) {
      if (std::string(sample.role) == "fusion") fusion = dds::FromWire(sample);
    });
    if (!fusion) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!fusion || fusion->frames == 0) return;  // a fresh run: nothing assembled yet
  const int64_t next = static_cast<int64_t>(fusion->last_frame_id) + 1;
  if (next <= first_) return;
  summary_.frames_skipped += next - first_;
  std::cerr << "tcap-edge " << pipeline_.camera().name() << ": fusion has assembled up to frame " << next - 1
            << "; starting at frame " << next << "\n";
  first_ = next;
}

bool EdgeLoop::WaitForAck(int frame) {
  if (frame <= first_) return true;
  const auto t0 = Clock::now();
  const auto until = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.ack_timeout_s));
  const bool acked = WaitFor(
      [&] {
        if (latest_skeletons_ < frame - 1) return false;
        if (!options_.apply_mask) return true;
        return latest_mask_ && static_cast<int64_t>(latest_mask_->header.frame_id) >= frame - 1;
      },
      until);
  ack_wait_.Add(MillisecondsSince(t0));
  if (!acked && !stop_) {
    ++summary_.ack_timeouts;
    std::cerr << "tcap-edge " << pipeline_.camera().name() << ": no acknowledgement of frame " << frame - 1
              << " from fusion within " << options_.ack_timeout_s << " s; sending frame " << frame << " anyway\n";
  }
  return acked;
}

void EdgeLoop::ApplyMask(int frame, dds::DetectionsMessage* message, const ViewDetections& view) {
  // Whatever arrived so far; a missing or stale mask never holds the frame back.
  TakeFeedback();
  const bool fresh = latest_mask_ && static_cast<int64_t>(latest_mask_->header.frame_id) < frame &&
                     static_cast<int64_t>(latest_mask_->header.frame_id) >= frame - options_.mask_max_age;
  bool applied = false;
  if (fresh) {
    try {
      options_.apply_mask(*latest_mask_, &message->view);
      applied = true;
    } catch (const std::exception&) {
      // A mask the applier cannot use (or a failed dump): this frame goes out without
      // priors, as detected (the applier may have touched the copy).
      message->view = view;
      ++summary_.malformed_masks;
      latest_mask_.reset();
    }
  }
  ++(applied ? summary_.frames_with_mask : summary_.frames_without_mask);
}

void EdgeLoop::PublishDetections(int frame, const ViewDetections& view) {
  const auto t0 = Clock::now();
  dds::DetectionsMessage message;
  message.header = header_;
  message.header.frame_id = static_cast<uint64_t>(frame);
  // Paced, a frame is "captured" when it is read from its file: capture-to-skeletons is then
  // the pipeline's latency, not how far the run is behind the videos' own clock.
  message.header.capture_time_ns = options_.paced ? read_ns_ : start_ns_ + (frame - first_) * period_ns_;
  message.layout = pipeline_.layout().name;
  message.view = view;
  if (options_.apply_mask) ApplyMask(frame, &message, view);
  auto wire = dds::ToWire(message);
  if (dds_.detections_writer.WriteStamped(*wire)) ++summary_.published;
  else ++summary_.dropped;
  published_ = Clock::now();
  publish_.Add(Milliseconds(published_ - t0));
  frame_header_ = message.header;
}

// The part stage of frame f, right after its detections went out (see PartMode).
void EdgeLoop::BootstrapFrame(int frame) {
  if (options_.parts == PartMode::kSynchronous) {
    const double wait_s = options_.paced ? options_.ack_timeout_s : options_.skeleton_deadline_ms / 1000;
    WaitFor([&] { return pipeline_.HasSkeletons(frame); },
            published_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s)));
    skeleton_wait_.Add(MillisecondsSince(published_));
  }
  const auto t0 = Clock::now();
  std::optional<std::vector<PartObservation>> parts = pipeline_.Bootstrap(frame);
  if (!parts) {
    ++summary_.late_skeletons;
    if (!options_.paced) return;  // paced: fusion counts on one sample per frame
  }
  dds::PartObservationsMessage message;
  message.header = frame_header_;
  if (parts) message.parts = std::move(*parts);
  auto wire = dds::ToWire(message);
  if (dds_.parts_writer.WriteStamped(*wire)) {
    ++summary_.part_samples;
    summary_.parts_published += static_cast<int64_t>(message.parts.size());
  } else {
    ++summary_.dropped;
  }
  if (!parts) return;
  ++summary_.frames_bootstrapped;
  bootstrap_.Add(MillisecondsSince(t0));
}

int64_t EdgeLoop::SkipToNewestDue(int64_t frame) {
  const auto now = Clock::now();
  const auto max_lag = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(options_.max_lag_ms));
  if (now < start_ + (frame + 1 - first_) * period_ + max_lag) return frame;
  const int64_t newest = std::min<int64_t>(last_, first_ + (now - start_) / period_);
  summary_.frames_behind += newest - frame;
  return newest;
}

void EdgeLoop::CountUnreachedFrames() {
  const auto now = Clock::now();
  if (options_.paced || now < start_) return;
  const int64_t newest = std::min<int64_t>(last_, first_ + (now - start_) / period_);
  if (newest <= reached_) return;
  summary_.frames_behind += newest - reached_;
  reached_ = newest;
}

EdgeRunSummary EdgeLoop::Run() {
  Start();
  // The frames before first_ are counted by Start (late start, fusion past them).
  reached_ = std::min(first_ - 1, last_);
  for (int64_t f = first_; f <= last_ && !stop_; ++f) {
    if (options_.paced && latest_skeletons_ >= f) {
      // Fusion is past these (a restart).
      const int64_t past = std::min<int64_t>(latest_skeletons_, last_);
      summary_.frames_skipped += past + 1 - f;
      reached_ = past;
      f = past + 1;
      if (f > last_) break;
    }
    if (!options_.paced) {
      f = SkipToNewestDue(f);
      std::this_thread::sleep_until(start_ + (f - first_) * period_);
    }
    reached_ = f;
    const auto detect_start = Clock::now();
    read_ns_ = dds::WallClockNs();
    std::optional<ViewDetections> view = pipeline_.Detect(static_cast<int>(f));
    if (view) {
      detect_.Add(MillisecondsSince(detect_start));
    } else if (options_.paced) {
      // Counted by the source (skips) and said on its log; fusion waits for every view of
      // a recorded frame, so the frame goes out without people instead of not at all.
      view = ViewDetections::Empty(pipeline_.layout().joint_count(), pipeline_.layout().limb_count());
    } else {
      continue;  // counted by the source (skips), said on its log
    }
    if (options_.paced) WaitForAck(static_cast<int>(f));
    PublishDetections(static_cast<int>(f), *view);
    TakeFeedback();
    if (pipeline_.bootstrapping()) BootstrapFrame(static_cast<int>(f));
    if (Clock::now() >= next_health_) {
      ReportHealth(static_cast<uint64_t>(f));
      next_health_ += std::chrono::seconds(1);
    }
  }
  CountUnreachedFrames();
  ReportHealth(static_cast<uint64_t>(std::max<int64_t>(reached_, 0)));
  Finish();
  return summary_;
}

void EdgeLoop::CountFrames() {
  summary_.frames_offered = std::max<int64_t>(0, reached_ - options_.first_frame + 1);
  const DetectionSkips skips = pipeline_.skips();
  const int64_t unpublished_skips = options_.paced ? 0 : skips.failed + skips.wrong_size;
  summary_.frames_lost = summary_.frames_behind + summary_.frames_late_start + summary_.frames_skipped +
                         summary_.dropped + unpublished_skips;
}

void EdgeLoop::ReportHealth(uint64_t frame_id) {
  CountFrames();
  dds::HealthReport report;
  report.node_id = options_.node_id;
  report.role = "edge";
  report.last_frame_id = frame_id;
  report.frames = static_cast<uint64_t>(summary_.published);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  report.fps = elapsed > 0 ? summary_.published / elapsed : 0;
  auto stage = [&](const char* name, const LatencyWindow& window) {
    const LatencySummary s = window.Summary();
    report.stages.push_back({name, s.p50, s.p90, s.p99, s.max, static_cast<uint32_t>(s.count)});
  };
  stage("publish", publish_);
  stage("detect", detect_);
  const DetectionSkips skips = pipeline_.skips();
  if (skips.failed + skips.wrong_size > 0) {
    report.counters.push_back({"frames_failed", static_cast<uint64_t>(skips.failed)});
    report.counters.push_back({"frames_wrong_size", static_cast<uint64_t>(skips.wrong_size)});
  }
  if (pipeline_.bootstrapping()) {
    if (bootstrap_.Summary().count > 0) stage("bootstrap", bootstrap_);
    if (skeleton_wait_.Summary().count > 0) stage("skeleton_wait", skeleton_wait_);
    report.counters.push_back({"parts_published", static_cast<uint64_t>(summary_.parts_published)});
    report.counters.push_back({"frames_bootstrapped", static_cast<uint64_t>(summary_.frames_bootstrapped)});
    report.counters.push_back({"late_skeletons", static_cast<uint64_t>(summary_.late_skeletons)});
  }
  if (options_.paced) stage("ack_wait", ack_wait_);
  report.dropped = static_cast<uint64_t>(summary_.dropped);
  // Frames never published, always reported (a zero says nothing was lost), with reasons.
  report.frames_lost = static_cast<uint64_t>(summary_.frames_lost);
  for (const auto& [name, value] : {std::pair{"frames_offered", summary_.frames_offered},
                                    std::pair{"frames_behind", summary_.frames_behind},
                                    std::pair{"frames_late_start", summary_.frames_late_start}})
    report.counters.push_back({name, static_cast<uint64_t>(value)});
  if (options_.paced) report.counters.push_back({"frames_skipped", static_cast<uint64_t>(summary_.frames_skipped)});
  report.counters.push_back({"skeletons_received", static_cast<uint64_t>(summary_.skeletons_received)});
  report.counters.push_back({"masks_received", static_cast<uint64_t>(summary_.masks_received)});
  if (options_.apply_mask)
    report.counters.push_back({"frames_without_mask", static_cast<uint64_t>(summary_.frames_without_mask)});
  auto wire = dds::ToWire(report);
  dds_.health_writer.WriteStamped(*wire);
}

void EdgeLoop::Finish() {
  const auto linger = std::chrono::milliseconds(static_cast<int64_t>(options_.linger_s * 1000));
  dds_.detections_writer.WaitForAcks(linger);
  if (pipeline_.bootstrapping()) dds_.parts_writer.WaitForAcks(linger);
  TakeFeedback();
  const LatencySummary s = publish_.Summary(), d = detect_.Summary(), b = bootstrap_.Summary(),
                       w = skeleton_wait_.Summary(), a = ack_wait_.Summary();
  summary_.publish_p50_ms = s.p50;
  summary_.publish_max_ms = s.max;
  summary_.detect_p50_ms = d.p50;
  summary_.detect_max_ms = d.max;
  summary_.frames_failed = pipeline_.skips().failed;
  summary_.frames_wrong_size = pipeline_.skips().wrong_size;
  summary_.bootstrap_p50_ms = b.p50;
  summary_.bootstrap_max_ms = b.max;
  summary_.skeleton_wait_p50_ms = w.p50;
  summary_.skeleton_wait_max_ms = w.max;
  summary_.ack_wait_p50_ms = a.p50;
  summary_.ack_wait_max_ms = a.max;
}

}  // namespace

EdgeRunSummary EdgeNode::Run(const std::atomic<bool>& stop) {
  EdgeLoop loop(options_, pipeline_, stop);
  return loop.Run();
}

}  // namespace tcap
