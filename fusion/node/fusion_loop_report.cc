#include "fusion/node/fusion_loop.h"

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "common/dds/topics.h"

namespace tcap::fusion_node_internal {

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

}  // namespace tcap::fusion_node_internal
