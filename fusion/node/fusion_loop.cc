#include "fusion/node/fusion_loop.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "common/body_model/builtin_model.h"
#include "common/dds/error.h"
#include "common/dds/mask_message.h"
#include "common/dds/topics.h"
#include "common/dds/waitset.h"
#include "common/io/keypoints3d_io.h"
#include "common/occupancy/mask_exr.h"
#include "common/skeleton/layout.h"
#include "common/metrics/stopwatch.h"

namespace tcap::fusion_node_internal {
namespace {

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

}  // namespace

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
    processing_.Add(MillisecondsSince(t0));
    PublishSkeletons(frame, people);
    if (viewer_) viewer_->ShowFrame(frame.frame_id, people, MillisecondsSince(t0));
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
  mask_latency_.Add(MillisecondsSince(t0));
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

}  // namespace tcap::fusion_node_internal
