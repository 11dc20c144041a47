#include "fusion/node/fusion_node.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "common/body_model/builtin_model.h"
#include "common/dds/convert.h"
#include "common/dds/error.h"
#include "common/dds/topics.h"
#include "common/dds/waitset.h"
#include "common/io/http_access.h"
#include "common/io/keypoints3d_io.h"
#include "common/metrics/latency.h"
#include "common/recording/recording_writer.h"
#include "common/skeleton/layout.h"
#include "common/occupancy/mask_exr.h"
#include "common/dds/mask_message.h"
#include "fusion/export/vmc_sender.h"
#include "fusion/node/check_worker.h"
#include "fusion/viewer/live_viewer.h"
#include "fusion/node/fit_worker.h"
#include "fusion/node/frame_accounting.h"
#include "fusion/node/fusion_endpoints.h"
#include "fusion/node/health_exporter.h"
#include "fusion/pipeline/fusion_pipeline.h"

namespace tcap {

void FusionNodeOptions::Validate() const {
  const SkeletonLayout* known = FindLayout(layout);
  if (!known) throw std::invalid_argument("FusionNodeOptions: layout '" + layout + "' is not BODY25, COCO17 or SHELF15");
  if (fit && known != &Body25Layout())
    throw std::invalid_argument("FusionNodeOptions: fit needs layout BODY25, not " + layout);
  if (!(idle_timeout_s > 0)) throw std::invalid_argument("FusionNodeOptions: idle_timeout_s must be > 0");
  if (!metrics_address.empty() && MetricsPort(metrics_address) != 0)  // throws naming a malformed address
    RequireTokenOffLoopback("FusionNodeOptions: metrics_address", metrics_address, metrics_token,
                            "set metrics_token (tcap-fusion --metrics-token-file FILE)");
  if (fit && out.empty()) throw std::invalid_argument("FusionNodeOptions: fit needs an output folder (out)");
  if (feedback && !fit) throw std::invalid_argument("FusionNodeOptions: feedback needs fit");
  if (!dump_masks.empty() && !feedback) throw std::invalid_argument("FusionNodeOptions: dump_masks needs feedback");
  if (!vmc.empty() && !fit) throw std::invalid_argument("FusionNodeOptions: vmc streams the fitted bodies: it needs fit");
  if (!vmc.empty()) exporter::ParseVmcAddress(vmc);  // throws naming a malformed address
  if (!viewer.empty()) viewer::ViewerServerOptions{viewer, viewer_three_dir, viewer_token}.Validate();
  if (feedback) occupancy.Validate();
  if (!(final_parts_wait_ms >= 0)) throw std::invalid_argument("FusionNodeOptions: final_parts_wait_ms must be >= 0");
  if (!(late_warning_fraction > 0 && late_warning_fraction <= 1))
    throw std::invalid_argument("FusionNodeOptions: late_warning_fraction must be in (0, 1]");
  if (!(late_window_s > 0)) throw std::invalid_argument("FusionNodeOptions: late_window_s must be > 0");
  if (check_calibration) calibration_check.Validate();
  association.Validate();
}

FusionNode::FusionNode(FusionNodeOptions options, std::vector<Camera> cameras)
    : options_(std::move(options)), cameras_(std::move(cameras)) {
  if (cameras_.empty()) throw std::invalid_argument("FusionNode: the rig has no camera");
  options_.assembly.camera_count = static_cast<int>(cameras_.size());
  options_.assembly.complete_frames = options_.recorded;
  if (options_.recorded) options_.idle_timeout_s = std::max(options_.idle_timeout_s, options_.assembly.stall_ms / 1000);
  options_.Validate();
  options_.assembly.Validate();
}

namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

FusionPipelineOptions PipelineOptions(const FusionNodeOptions& options) {
  FusionPipelineOptions p;
  p.layout = options.layout;
  p.association = options.association;
  p.fit = options.fit;
  p.fitting = options.fitting;
  p.fitting.threads = 1;  // the network loop keeps a core
  p.feedback = options.feedback;
  p.occupancy = options.occupancy;
  return p;
}

/// A processed frame waiting to be fitted (see FusionNodeOptions::fit and ::recorded).
struct PendingFit {
  int64_t frame = 0;
  std::vector<Skeleton3D> people;
  std::vector<bool> present;  ///< cameras that delivered the frame
  Clock::time_point processed;
};

/// One run of the node: the loop's state and its steps.
class FusionLoop {
 public:
  FusionLoop(const FusionNodeOptions& options, const std::vector<Camera>& cameras);
  FusionRunSummary Run(const std::atomic<bool>& stop);

 private:
  bool Finished() const;
  void TakeDetections();
  /// Throws MalformedSample when `camera` (a sample's header.camera_id) is not
  /// `partition_camera`, the camera whose partition the sample came through.
  void RequireCameraOfPartition(int partition_camera, int camera) const;
  void AcceptDetections(int partition_camera, dds::DetectionsMessage message);
  void TakeParts();
  void AcceptParts(int partition_camera, dds::PartObservationsMessage message);
  void Process(std::vector<AssembledFrame> frames);
  void PublishSkeletons(const AssembledFrame& frame, const std::vector<Skeleton3D>& people);
  void CheckCalibration(const AssembledFrame& frame, const std::vector<Skeleton3D>& people);
  bool FitReady(const PendingFit& pending, bool draining) const;
  void SubmitReadyFits(bool draining);
  void PublishMasks(const FittedFrame& fitted);
  /// Streams the fitted people with VMC (fit worker thread).
  void StreamVmc(const FittedFrame& fitted);
  void WarnWhenLate(Clock::time_point now);
  void ReportHealth();
  void ExportHealth();
  void WaitForLastParts(const std::atomic<bool>& stop);
  void Finish();

  const FusionNodeOptions& options_;
  const std::vector<Camera>& cameras_;
  const SkeletonLayout& layout_;
  FusionEndpoints dds_;
  std::optional<HealthExporter> exporter_;
  FrameAssembler assembler_;
  FusionPipeline pipeline_;
  std::optional<CheckWorker> checker_;  ///< check_calibration with >= 3 cameras
  std::filesystem::path keypoints_folder_;
  RecordingWriter recorder_;
  FusionRunSummary summary_;
  FrameAccounting accounting_{options_.expected_frames};
  LatencyWindow end_to_end_{100000}, processing_{100000};
  std::map<int64_t, int64_t> capture_ns_of_frame_;  ///< earliest capture time per waiting frame
  /// Part observations by frame until the frame is fitted, and the cameras that sent them.
  std::map<int64_t, std::vector<PartObservation>> parts_of_frame_;
  std::map<int64_t, std::set<int>> part_cameras_of_frame_;
  std::deque<PendingFit> fits_;
  int64_t last_fitted_ = -1;
  // Feedback: the fit worker renders, encodes and writes the masks of each fitted frame
  // (Cyclone's writers are thread-safe); the counters are read once the worker finished.
  std::atomic<int64_t> masks_published_{0}, masks_dumped_{0};
  std::optional<exporter::VmcSender> vmc_;  // used by the fit worker's thread only
  std::optional<viewer::LiveViewer> viewer_;
  std::mutex mask_latency_mutex_;
  LatencyWindow mask_latency_{100000};
  std::optional<FitWorker> fitter_;  // last: joined before what its listener uses goes
  const Clock::time_point start_ = Clock::now();
  Clock::time_point last_sample_ = start_, next_health_ = start_ + std::chrono::seconds(1);
  bool any_sample_ = false;
  /// Live mode lateness over the current warning window.
  Clock::time_point late_window_start_ = start_;
  int64_t window_missing_ = 0, window_expected_ = 0;
};

FusionLoop::FusionLoop(const FusionNodeOptions& options, const std::vector<Camera>& cameras)
    : options_(options),
      cameras_(cameras),
      layout_(*FindLayout(options.layout)),
      dds_(options, cameras),
      assembler_(options.assembly, layout_),
      pipeline_(BuiltinBodyModel(), cameras, PipelineOptions(options)) {
  if (!options_.metrics_address.empty())
    exporter_.emplace(options_.metrics_address, std::chrono::nanoseconds(dds::kHealthDeadline), options_.metrics_token);
  if (options_.check_calibration && cameras_.size() >= 3) checker_.emplace(cameras_, options_.calibration_check);
  if (!options_.out.empty()) {
    keypoints_folder_ = std::filesystem::path(options_.out) / "keypoints3d";
    std::filesystem::create_directories(keypoints_folder_);
  }
  // Process crash safety without a disk flush per sample: each record still reaches the OS
  // at once; a power cut may lose the last records, and the reader recovers the rest.
  if (!options_.record.empty()) recorder_.Open(options_.record, cameras_, layout_, RecordingWriterOptions{false});
  if (!options_.dump_masks.empty()) std::filesystem::create_directories(options_.dump_masks);
  if (!options_.viewer.empty()) {
    viewer_.emplace(viewer::ViewerServerOptions{options_.viewer, options_.viewer_three_dir, options_.viewer_token}, cameras_,
                    BuiltinBodyModel(), options_.node_id);
    std::cerr << "tcap-fusion: viewer at " << viewer_->server().url() << "\n";
  }
  if (options_.fit) {
    FitListener listener;
    if (!options_.vmc.empty()) vmc_.emplace(exporter::ParseVmcAddress(options_.vmc));
    listener = [this](const FittedFrame& fitted) {
      if (options_.feedback) PublishMasks(fitted);
      if (vmc_) StreamVmc(fitted);
      if (viewer_) viewer_->SetFits(fitted.people);
    };
    fitter_.emplace(pipeline_, options_.out, std::move(listener));
  }
}

bool FusionLoop::Finished() const {
  if (options_.expected_frames >= 0 && assembler_.last_assembled() >= options_.expected_frames - 1) return true;
  const auto now = Clock::now();
  const auto idle = std::chrono::duration<double>(options_.idle_timeout_s);
  if (any_sample_) return now - last_sample_ > idle;
  return now - start_ > idle * 6;
}

FusionRunSummary FusionLoop::Run(const std::atomic<bool>& stop) {
  while (!stop && !Finished()) {
    auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(100));
    if (const auto deadline = assembler_.NextDeadline())
      wait = std::max(std::chrono::nanoseconds(0), std::min(wait, std::chrono::nanoseconds(*deadline - Clock::now())));
    dds_.waitset.Wait(wait);
    TakeDetections();
    TakeParts();
    summary_.max_pending_frames = std::max(summary_.max_pending_frames, assembler_.pending_frames());
    Process(assembler_.Poll(Clock::now()));
    SubmitReadyFits(false);
    WarnWhenLate(Clock::now());
    if (exporter_) ExportHealth();
    if (Clock::now() >= next_health_) {
      ReportHealth();
      next_health_ += std::chrono::seconds(1);
    }
  }
  Process(assembler_.Flush());
  WaitForLastParts(stop);
  Finish();
  return summary_;
}

void FusionLoop::TakeDetections() {
  for (size_t c = 0; c < cameras_.size(); ++c) {
    dds_.detections_readers[c].Take([&](const tcap_BodyDetections& sample, const dds_sample_info_t&) {
      try {
        AcceptDetections(static_cast<int>(c), dds::FromWire(sample));
      } catch (const dds::MalformedSample&) {
        ++summary_.malformed;
      }
      any_sample_ = true;
      last_sample_ = Clock::now();
    });
  }
}

void FusionLoop::RequireCameraOfPartition(int partition_camera, int camera) const {
  // With security on, only that camera's edge may write in its partition; with it off, a
  // sample claiming another camera is a mis-set or forging edge either way.
  if (camera != partition_camera)
    throw dds::MalformedSample("a sample claiming camera " + std::to_string(camera) + " in the partition of camera " +
                               cameras_[static_cast<size_t>(partition_camera)].name());
}

void FusionLoop::AcceptDetections(int partition_camera, dds::DetectionsMessage message) {
  // An edge of another backend (or a mis-set rig): its joints are not this layout's.
  if (FindLayout(message.layout) != &layout_) throw dds::MalformedSample("detections in layout " + message.layout);
  RequireCameraOfPartition(partition_camera, message.header.camera_id);
  const int64_t capture_ns = message.header.capture_time_ns;
  const int64_t frame_id = static_cast<int64_t>(message.header.frame_id);
  const int camera = message.header.camera_id;
  if (!message.view.tau_person_ids.empty()) ++summary_.views_with_tau;
  // Only what assembly may take is recorded: a corrupt or forged frame id stays out of the file.
  if (recorder_.is_open() && frame_id > assembler_.last_assembled() && assembler_.InWindow(frame_id))
    recorder_.Append(camera, frame_id, capture_ns, message.header.send_time_ns, message.view);
  const SampleVerdict verdict = assembler_.Add(camera, frame_id, std::move(message.view), Clock::now());
  if (verdict == SampleVerdict::kBadCamera) ++summary_.malformed;  // no camera to count it against
  if (verdict == SampleVerdict::kAccepted) {
    auto [it, inserted] = capture_ns_of_frame_.emplace(frame_id, capture_ns);
    if (!inserted) it->second = std::min(it->second, capture_ns);
  }
}

void FusionLoop::TakeParts() {
  for (size_t c = 0; c < cameras_.size(); ++c)
    dds_.parts_readers[c].Take([&](const tcap_PartObservations& sample, const dds_sample_info_t&) {
      try {
        AcceptParts(static_cast<int>(c), dds::FromWire(sample));
      } catch (const dds::MalformedSample&) {
        ++summary_.parts_malformed;
      }
    });
}

void FusionLoop::AcceptParts(int partition_camera, dds::PartObservationsMessage message) {
  RequireCameraOfPartition(partition_camera, message.header.camera_id);
  const int camera = message.header.camera_id;
  const int64_t frame_id = static_cast<int64_t>(message.header.frame_id);
  if (!assembler_.InWindow(frame_id)) {
    ++summary_.parts_out_of_window;
    return;
  }
  ++summary_.part_samples;
  summary_.parts_received += static_cast<int64_t>(message.parts.size());
  if (recorder_.is_open())
    recorder_.AppendPartObservations(camera, frame_id, message.header.capture_time_ns, message.header.send_time_ns,
                                     message.parts);
  if (!fitter_) return;
  if (frame_id <= last_fitted_) {
    summary_.parts_after_fit += static_cast<int64_t>(message.parts.size());
    return;
  }
  part_cameras_of_frame_[frame_id].insert(camera);
  auto& parts = parts_of_frame_[frame_id];
  parts.insert(parts.end(), std::make_move_iterator(message.parts.begin()),
               std::make_move_iterator(message.parts.end()));
}

void FusionLoop::Process(std::vector<AssembledFrame> frames) {
  for (AssembledFrame& frame : frames) {
    const auto t0 = Clock::now();
    std::vector<Skeleton3D> people = pipeline_.Associate(frame.views);
    processing_.Add(MsSince(t0));
    PublishSkeletons(frame, people);
    if (viewer_) viewer_->ShowFrame(frame.frame_id, people, MsSince(t0));
    CheckCalibration(frame, people);
    ++summary_.frames;
    accounting_.Assembled(frame.frame_id);
    summary_.complete_frames += frame.complete;
    summary_.frames_with_people += !people.empty();
    const int64_t missing = std::count(frame.present.begin(), frame.present.end(), false);
    summary_.views_missing += missing;
    summary_.views_expected += static_cast<int64_t>(frame.present.size());
    window_missing_ += missing;
    window_expected_ += static_cast<int64_t>(frame.present.size());
    if (fitter_) fits_.push_back({frame.frame_id, std::move(people), frame.present, Clock::now()});
  }
}

void FusionLoop::PublishSkeletons(const AssembledFrame& frame, const std::vector<Skeleton3D>& people) {
  dds::SkeletonsMessage message;
  message.layout = layout_.name;
  message.persons = people;
  message.header.frame_id = static_cast<uint64_t>(frame.frame_id);
  message.header.node_id = options_.node_id;
  if (const auto it = capture_ns_of_frame_.find(frame.frame_id); it != capture_ns_of_frame_.end())
    message.header.capture_time_ns = it->second;
  // Frames up to this one are done; one discarded by assembly must not stay here for good.
  capture_ns_of_frame_.erase(capture_ns_of_frame_.begin(), capture_ns_of_frame_.upper_bound(frame.frame_id));
  auto wire = dds::ToWire(message);
  dds_.skeletons_writer.WriteStamped(*wire);
  if (recorder_.is_open())
    recorder_.Append(frame.frame_id, message.header.capture_time_ns, wire->header.send_time_ns, message.persons);
  // After the recording: a frame with a file is a frame the recording holds, even when the
  // node is killed between the two.
  if (!keypoints_folder_.empty())
    WriteKeypoints3D((keypoints_folder_ / Keypoints3DFileName(static_cast<int>(frame.frame_id))).string(), people);
  // Capture (edge clock) to publish (this clock): across hosts this needs synchronised clocks.
  if (message.header.capture_time_ns > 0)
    end_to_end_.Add((wire->header.send_time_ns - message.header.capture_time_ns) / 1e6);
}

// After the skeletons are out, and on the check's own thread (CheckWorker), so the check
// never delays them nor the reading of the edges' samples.
void FusionLoop::CheckCalibration(const AssembledFrame& frame, const std::vector<Skeleton3D>& people) {
  if (checker_) checker_->Submit(frame.frame_id, frame.views, people);
}

bool FusionLoop::FitReady(const PendingFit& pending, bool draining) const {
  if (!options_.recorded) {
    // Live: frame t - 1's parts have had a frame period to arrive once frame t is processed.
    return draining || fits_.size() > 1;
  }
  if (!options_.expect_parts || draining) return true;
  const auto stalled = std::chrono::duration<double, std::milli>(options_.assembly.stall_ms);
  if (Clock::now() - pending.processed > stalled) return true;  // an edge died before its parts
  const auto it = part_cameras_of_frame_.find(pending.frame);
  for (size_t c = 0; c < pending.present.size(); ++c)
    if (pending.present[c] && (it == part_cameras_of_frame_.end() || !it->second.count(static_cast<int>(c))))
      return false;
  return true;
}

void FusionLoop::SubmitReadyFits(bool draining) {
  while (!fits_.empty() && FitReady(fits_.front(), draining)) {
    PendingFit pending = std::move(fits_.front());
    fits_.pop_front();
    std::vector<PartObservation> parts;
    if (const auto it = parts_of_frame_.find(pending.frame); it != parts_of_frame_.end()) parts = std::move(it->second);
    // In camera order whatever order they arrived in, so the fit does not depend on timing.
    std::stable_sort(parts.begin(), parts.end(), [](const PartObservation& a, const PartObservation& b) {
      return a.view < b.view;
    });
    parts_of_frame_.erase(parts_of_frame_.begin(), parts_of_frame_.upper_bound(pending.frame));
    part_cameras_of_frame_.erase(part_cameras_of_frame_.begin(), part_cameras_of_frame_.upper_bound(pending.frame));
    fitter_->Submit(pending.frame, std::move(pending.people), std::move(parts));
    last_fitted_ = pending.frame;
  }
}

void FusionLoop::StreamVmc(const FittedFrame& fitted) {
  const double time_s = std::chrono::duration<double>(Clock::now() - start_).count();
  vmc_->Send(BuiltinBodyModel(), fitted.people, time_s);
}

void FusionLoop::PublishMasks(const FittedFrame& fitted) {
  const auto t0 = Clock::now();
  for (size_t c = 0; c < fitted.maps.size(); ++c) {
    dds::Header header;
    header.camera_id = static_cast<int>(c);
    header.frame_id = static_cast<uint64_t>(fitted.frame);
    header.node_id = options_.node_id;
    header.capture_time_ns = dds::WallClockNs();
    auto wire = dds::ToWire(MaskFromOccupancy(fitted.maps[c], cameras_[c], header));
    if (dds_.masks_writers[c].WriteStamped(*wire)) ++masks_published_;
    if (!options_.dump_masks.empty()) {
      WriteMaskExr(MaskExrPath(options_.dump_masks, fitted.frame, static_cast<int>(c)), fitted.maps[c]);
      ++masks_dumped_;
    }
  }
  std::lock_guard lock(mask_latency_mutex_);
  mask_latency_.Add(MsSince(t0));
}

void FusionLoop::WarnWhenLate(Clock::time_point now) {
  if (options_.recorded) return;  // nothing is late there: views missing are dead edges
  if (now - late_window_start_ < std::chrono::duration<double>(options_.late_window_s)) return;
  if (window_expected_ > 0 && window_missing_ > options_.late_warning_fraction * window_expected_) {
    ++summary_.late_warnings;
    std::cerr << fmt::format(
        "tcap-fusion: warning: {} of the last {} views ({:.0f} %) missed the {:.0f} ms deadline: the edges are slower "
        "than the frame rate. For video files or image folders run recorded (tcap process, or the cluster's video "
        "sources), or raise --deadline-ms\n",
        window_missing_, window_expected_, 100.0 * window_missing_ / window_expected_, options_.assembly.deadline_ms);
  }
  late_window_start_ = now;
  window_missing_ = window_expected_ = 0;
}

void FusionLoop::ReportHealth() {
  dds::HealthReport report;
  report.node_id = options_.node_id;
  report.role = "fusion";
  report.last_frame_id = static_cast<uint64_t>(std::max<int64_t>(0, assembler_.last_assembled()));
  report.frames = static_cast<uint64_t>(summary_.frames);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  report.fps = elapsed > 0 ? summary_.frames / elapsed : 0;
  for (const auto& [name, window] : {std::pair{"processing", &processing_}, std::pair{"end_to_end", &end_to_end_}}) {
    const LatencySummary s = window->Summary();
    report.stages.push_back({name, s.p50, s.p90, s.p99, s.max, static_cast<uint32_t>(s.count)});
  }
  report.queue_depths.push_back({"pending_frames", static_cast<uint64_t>(assembler_.pending_frames())});
  if (checker_) {
    const LatencySummary s = checker_->Latency();
    report.stages.push_back({"calibration_check", s.p50, s.p90, s.p99, s.max, static_cast<uint32_t>(s.count)});
    report.counters.push_back({"calibration_check_skipped", static_cast<uint64_t>(checker_->skipped())});
    for (const CameraCheck& c : checker_->Cameras())
      report.calibration.push_back({c.camera, c.latest.median_px, c.latest.p90_px, c.latest.shift_px,
                                    static_cast<uint32_t>(c.latest.count), c.moved, c.moved_at_frame});
  }
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const CameraDelivery& d = assembler_.delivery()[c];
    report.late += static_cast<uint64_t>(d.late);
    report.counters.push_back({"missing_" + cameras_[c].name(), static_cast<uint64_t>(d.missing)});
    report.counters.push_back({"out_of_window_" + cameras_[c].name(), static_cast<uint64_t>(d.out_of_window)});
  }
  report.dropped = static_cast<uint64_t>(summary_.malformed);
  AddFrameAccounting(accounting_, cameras_, assembler_.delivery(), &report);
  report.counters.push_back({"parts_received", static_cast<uint64_t>(summary_.parts_received)});
  report.counters.push_back({"parts_malformed", static_cast<uint64_t>(summary_.parts_malformed)});
  report.counters.push_back({"parts_out_of_window", static_cast<uint64_t>(summary_.parts_out_of_window)});
  report.counters.push_back({"clock_jumps", static_cast<uint64_t>(assembler_.clock_jumps())});
  if (fitter_) report.queue_depths.push_back({"fit_backlog", static_cast<uint64_t>(fitter_->backlog())});
  auto wire = dds::ToWire(report);
  dds_.health_writer.WriteStamped(*wire);
}

// Every node's report, this node's own included (DDS delivers it locally too).
void FusionLoop::ExportHealth() {
  dds_.health_reader->Take([&](const tcap_NodeHealth& sample, const dds_sample_info_t&) {
    exporter_->Update(dds::FromWire(sample), Clock::now());
  });
  exporter_->ExpireStale(Clock::now());
}

void FusionLoop::WaitForLastParts(const std::atomic<bool>& stop) {
  TakeParts();
  SubmitReadyFits(false);
  if (!fits_.empty()) {
    // The last frames' parts come one round trip after their skeletons (synchronous mode).
    // Recorded, every edge sends one part sample per frame however slow its networks are,
    // so the wait is that of a stalled edge: a loaded machine must not change the last fit.
    const double wait_ms = options_.recorded && options_.expect_parts
                               ? std::max(options_.final_parts_wait_ms, options_.assembly.stall_ms)
                               : options_.final_parts_wait_ms;
    const auto until =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(wait_ms));
    while (Clock::now() < until && !stop && !fits_.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      TakeParts();
      SubmitReadyFits(false);
    }
  }
  if (fitter_) SubmitReadyFits(true);
}

void FusionLoop::Finish() {
  accounting_.Finish();
  ReportHealth();
  dds_.skeletons_writer.WaitForAcks(std::chrono::milliseconds(2000));
  TakeParts();  // parts still arriving are recorded (and counted as after the fit)
  if (fitter_) {
    const FitStats f = fitter_->Finish();
    summary_.smpl_frames = f.frames;
    summary_.fitted_bodies = f.bodies;
    summary_.fit_hand_views = f.hand_views;
    summary_.fit_face_views = f.face_views;
    summary_.fit_failures = f.failures;
    summary_.fit_p50_ms = f.fit_p50_ms;
    summary_.fit_max_ms = f.fit_max_ms;
    summary_.masks_published = masks_published_;
    if (vmc_) {
      summary_.vmc_bundles = vmc_->sent();
      summary_.vmc_skipped = vmc_->skipped();
    }
    summary_.masks_dumped = masks_dumped_;
    const LatencySummary m = mask_latency_.Summary();
    summary_.mask_p50_ms = m.p50;
    summary_.mask_max_ms = m.max;
    // The last frame's masks go to edges that may still be running (or gone: best effort).
    for (const auto& writer : dds_.masks_writers) writer.WaitForAcks(std::chrono::milliseconds(200));
  }
  summary_.joints_refined = pipeline_.joints_refined();
  if (checker_) summary_.calibration = checker_->Finish();
  recorder_.Close();
  summary_.cameras = assembler_.delivery();
  for (const CameraDelivery& d : summary_.cameras) summary_.out_of_window += d.out_of_window;
  summary_.clock_jumps = assembler_.clock_jumps();
  summary_.frames_lost = accounting_.frames_lost();
  for (const CameraDelivery& d : summary_.cameras) summary_.cameras_lost.push_back(accounting_.CameraLost(d));
  const LatencySummary p = processing_.Summary();
  summary_.processing_p50_ms = p.p50;
  summary_.processing_p99_ms = p.p99;
  summary_.processing_max_ms = p.max;
  const LatencySummary e = end_to_end_.Summary();
  summary_.end_to_end_p50_ms = e.p50;
  summary_.end_to_end_p90_ms = e.p90;
  summary_.end_to_end_p99_ms = e.p99;
  summary_.end_to_end_max_ms = e.max;
}

}  // namespace

FusionRunSummary FusionNode::Run(const std::atomic<bool>& stop) {
  FusionLoop loop(options_, cameras_);
  return loop.Run(stop);
}

}  // namespace tcap
