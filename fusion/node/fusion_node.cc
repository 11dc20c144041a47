#include "fusion/node/fusion_node.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "common/dds/convert.h"
#include "common/dds/error.h"
#include "common/dds/topics.h"
#include "common/body_model/builtin_model.h"
#include "common/dds/waitset.h"
#include "common/io/keypoints3d_io.h"
#include "common/metrics/latency.h"
#include "common/recording/recording_writer.h"
#include "common/skeleton/layout.h"
#include "fusion/association/four_d_associator.h"
#include "fusion/feedback/extremity_refinement.h"
#include "fusion/feedback/mask_exr.h"
#include "fusion/feedback/mask_message.h"
#include "fusion/feedback/render_occupancy.h"
#include "fusion/node/fit_worker.h"
#include "fusion/node/health_exporter.h"

namespace tcap {

void FusionNodeOptions::Validate() const {
  const SkeletonLayout* known = FindLayout(layout);
  if (!known) throw std::invalid_argument("FusionNodeOptions: layout '" + layout + "' is not BODY25, COCO17 or SHELF15");
  if (fit && known != &Body25Layout())
    throw std::invalid_argument("FusionNodeOptions: fit needs layout BODY25, not " + layout);
  if (!(idle_timeout_s > 0)) throw std::invalid_argument("FusionNodeOptions: idle_timeout_s must be > 0");
  if (!metrics_address.empty()) MetricsPort(metrics_address);  // throws naming a malformed address
  if (fit && out.empty()) throw std::invalid_argument("FusionNodeOptions: fit needs an output folder (out)");
  if (feedback && !fit) throw std::invalid_argument("FusionNodeOptions: feedback needs fit");
  if (!dump_masks.empty() && !feedback) throw std::invalid_argument("FusionNodeOptions: dump_masks needs feedback");
  if (feedback) occupancy.Validate();
  if (!(final_parts_wait_ms >= 0)) throw std::invalid_argument("FusionNodeOptions: final_parts_wait_ms must be >= 0");
  association.Validate();
}

FusionNode::FusionNode(FusionNodeOptions options, std::vector<Camera> cameras)
    : options_(std::move(options)), cameras_(std::move(cameras)) {
  if (cameras_.empty()) throw std::invalid_argument("FusionNode: the rig has no camera");
  options_.assembly.camera_count = static_cast<int>(cameras_.size());
  options_.Validate();
  options_.assembly.Validate();
}

FusionRunSummary FusionNode::Run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  FusionRunSummary summary;
  dds::Participant participant(options_.dds);
  dds::Topic<tcap_BodyDetections> detections_topic(participant);
  dds::Topic<tcap_Skeletons> skeletons_topic(participant);
  dds::Topic<tcap_NodeHealth> health_topic(participant);
  dds::Reader<tcap_BodyDetections> detections_reader(participant, detections_topic);
  dds::Writer<tcap_Skeletons> skeletons_writer(participant, skeletons_topic);
  dds::Writer<tcap_NodeHealth> health_writer(participant, health_topic);
  dds::Topic<tcap_PartObservations> parts_topic(participant);
  dds::Reader<tcap_PartObservations> parts_reader(participant, parts_topic);
  dds::ReadCondition data(detections_reader);
  dds::WaitSet waitset(participant);
  waitset.Attach(data, 1);
  // The health reader is not on the waitset: the loop wakes at least every 100 ms anyway,
  // soon enough for 1 Hz reports, and detections keep the wake-ups they had.
  std::optional<HealthExporter> exporter;
  std::optional<dds::Reader<tcap_NodeHealth>> health_reader;
  if (!options_.metrics_address.empty()) {
    exporter.emplace(options_.metrics_address);
    health_reader.emplace(participant, health_topic);
  }

  const SkeletonLayout& layout = *FindLayout(options_.layout);
  FrameAssembler assembler(options_.assembly, layout);
  FourDAssociator associator(cameras_, layout, options_.association);
  std::filesystem::path folder;
  if (!options_.out.empty()) {
    folder = std::filesystem::path(options_.out) / "keypoints3d";
    std::filesystem::create_directories(folder);
  }
  // Process crash safety without a disk flush per sample: each record still reaches the OS
  // at once; a power cut may lose the last records, and the reader recovers the rest.
  RecordingWriter recorder;
  if (!options_.record.empty()) recorder.Open(options_.record, cameras_, layout, RecordingWriterOptions{false});
  LatencyWindow end_to_end(100000), processing(100000);
  // Part observations by frame, until the frame is handed to the fitter; the frame waiting
  // for its parts (see FusionNodeOptions::fit) and the last frame handed over.
  std::map<int64_t, std::vector<PartObservation>> parts_of_frame;
  std::optional<std::pair<int64_t, std::vector<Skeleton3D>>> fit_pending;
  int64_t last_fitted = -1;
  // Feedback: the fit worker renders, encodes and writes the masks of each fitted frame
  // (Cyclone's writers are thread-safe); the counters are read once the worker finished.
  std::optional<dds::Topic<tcap_VisibilityMask>> masks_topic;
  std::optional<dds::Writer<tcap_VisibilityMask>> masks_writer;
  std::atomic<int64_t> masks_published{0}, masks_dumped{0};
  std::mutex mask_latency_mutex;
  LatencyWindow mask_latency(100000);
  FitListener publish_masks;
  // Feedback into the tracks: per fitted person the skeleton the fit started from and the
  // fitted extremities, waiting for the network thread (CarryRefinement).
  struct PendingRefinement {
    Skeleton3D at_fit;
    Eigen::Matrix3Xd fitted;
    std::vector<bool> refine;
  };
  std::mutex refine_mutex;
  std::vector<PendingRefinement> pending_refinements;
  if (options_.feedback) {
    masks_topic.emplace(participant);
    masks_writer.emplace(participant, *masks_topic);
    if (!options_.dump_masks.empty()) std::filesystem::create_directories(options_.dump_masks);
    publish_masks = [&](int64_t frame, const BodyModel& model, const std::vector<Skeleton3D>& skeletons,
                        const std::vector<FittedBody>& fitted) {
      {
        std::lock_guard lock(refine_mutex);
        for (size_t i = 0; i < fitted.size() && i < skeletons.size(); ++i) {
          auto [joints, refine] = RefinedExtremities(model, fitted[i]);
          pending_refinements.push_back({skeletons[i], std::move(joints), std::move(refine)});
        }
      }
      const auto t0 = Clock::now();
      const std::vector<OccupancyMap> maps = RenderOccupancy(model, cameras_, fitted, options_.occupancy);
      for (size_t c = 0; c < maps.size(); ++c) {
        dds::Header header;
        header.camera_id = static_cast<int>(c);
        header.frame_id = static_cast<uint64_t>(frame);
        header.node_id = options_.node_id;
        header.capture_time_ns = dds::WallClockNs();
        auto wire = dds::ToWire(MaskFromOccupancy(maps[c], cameras_[c], header));
        if (masks_writer->WriteStamped(*wire)) ++masks_published;
        if (!options_.dump_masks.empty()) {
          WriteMaskExr(MaskExrPath(options_.dump_masks, frame, static_cast<int>(c)), maps[c]);
          ++masks_dumped;
        }
      }
      std::lock_guard lock(mask_latency_mutex);
      mask_latency.Add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    };
  }
  std::optional<FitWorker> fitter;  // after what its listener uses: joined before those go
  if (options_.fit) {
    FittingOptions fitting = options_.fitting;
    fitting.threads = 1;
    fitter.emplace(BuiltinBodyModel(), cameras_, fitting, options_.out, publish_masks);
  }
  auto submit_pending_fit = [&] {
    if (!fit_pending) return;
    const int64_t frame = fit_pending->first;
    std::vector<PartObservation> parts;
    if (const auto it = parts_of_frame.find(frame); it != parts_of_frame.end()) parts = std::move(it->second);
    parts_of_frame.erase(parts_of_frame.begin(), parts_of_frame.upper_bound(frame));
    fitter->Submit(frame, std::move(fit_pending->second), std::move(parts));
    last_fitted = frame;
    fit_pending.reset();
  };
  auto take_parts = [&] {
    parts_reader.Take([&](const tcap_PartObservations& sample, const dds_sample_info_t&) {
      try {
        dds::PartObservationsMessage message = dds::FromWire(sample);
        const int camera = message.header.camera_id;
        const int64_t frame_id = static_cast<int64_t>(message.header.frame_id);
        if (camera < 0 || camera >= static_cast<int>(cameras_.size())) {
          ++summary.parts_malformed;
          return;
        }
        ++summary.part_samples;
        summary.parts_received += static_cast<int64_t>(message.parts.size());
        if (recorder.is_open())
          recorder.AppendPartObservations(camera, frame_id, message.header.capture_time_ns, message.header.send_time_ns,
                                          message.parts);
        if (!fitter) return;
        if (frame_id <= last_fitted) {
          summary.parts_after_fit += static_cast<int64_t>(message.parts.size());
          return;
        }
        auto& parts = parts_of_frame[frame_id];
        parts.insert(parts.end(), std::make_move_iterator(message.parts.begin()),
                     std::make_move_iterator(message.parts.end()));
      } catch (const dds::MalformedSample&) {
        ++summary.parts_malformed;
      }
    });
  };
  std::map<int64_t, int64_t> capture_ns_of_frame;  ///< earliest capture time per waiting frame
  const auto start = Clock::now();
  auto last_sample = start;
  bool any_sample = false;
  auto next_health = start + std::chrono::seconds(1);

  auto report_health = [&] {
    dds::HealthReport report;
    report.node_id = options_.node_id;
    report.role = "fusion";
    report.last_frame_id = static_cast<uint64_t>(std::max<int64_t>(0, assembler.last_assembled()));
    report.frames = static_cast<uint64_t>(summary.frames);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    report.fps = elapsed > 0 ? summary.frames / elapsed : 0;
    for (const auto& [name, window] : {std::pair{"processing", &processing}, std::pair{"end_to_end", &end_to_end}}) {
      const LatencySummary s = window->Summary();
      report.stages.push_back({name, s.p50, s.p90, s.p99, s.max, static_cast<uint32_t>(s.count)});
    }
    report.queue_depths.push_back({"pending_frames", static_cast<uint64_t>(assembler.pending_frames())});
    for (size_t c = 0; c < cameras_.size(); ++c) {
      const CameraDelivery& d = assembler.delivery()[c];
      report.late += static_cast<uint64_t>(d.late);
      report.counters.push_back({"missing_" + cameras_[c].name(), static_cast<uint64_t>(d.missing)});
    }
    report.dropped = static_cast<uint64_t>(summary.malformed);
    report.counters.push_back({"parts_received", static_cast<uint64_t>(summary.parts_received)});
    report.counters.push_back({"parts_malformed", static_cast<uint64_t>(summary.parts_malformed)});
    if (fitter) report.queue_depths.push_back({"fit_backlog", static_cast<uint64_t>(fitter->backlog())});
    auto wire = dds::ToWire(report);
    health_writer.WriteStamped(*wire);
  };

  // Every node's report, this node's own included (DDS delivers it locally too).
  auto export_health = [&] {
    health_reader->Take([&](const tcap_NodeHealth& sample, const dds_sample_info_t&) {
      exporter->Update(dds::FromWire(sample), Clock::now());
    });
    exporter->ExpireStale(Clock::now());
  };

  auto process = [&](std::vector<AssembledFrame> frames) {
    for (AssembledFrame& frame : frames) {
      const auto t0 = Clock::now();
      dds::SkeletonsMessage message;
      message.layout = layout.name;
      message.persons = associator.Process(frame.views);
      if (options_.feedback) {
        // The latest fits' wrists and heads, carried to this frame, refine the tracks.
        std::vector<PendingRefinement> refinements;
        {
          std::lock_guard lock(refine_mutex);
          refinements.swap(pending_refinements);
        }
        for (const PendingRefinement& r : refinements) {
          for (const Skeleton3D& latest : message.persons) {
            if (latest.id != r.at_fit.id) continue;
            const auto [targets, refine] = CarryRefinement(r.fitted, r.refine, r.at_fit, latest);
            summary.joints_refined += associator.RefineJoints(latest.id, targets, refine);
          }
        }
      }
      processing.Add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      if (!folder.empty())
        WriteKeypoints3D((folder / Keypoints3DFileName(static_cast<int>(frame.frame_id))).string(), message.persons);
      message.header.frame_id = static_cast<uint64_t>(frame.frame_id);
      message.header.node_id = options_.node_id;
      if (const auto it = capture_ns_of_frame.find(frame.frame_id); it != capture_ns_of_frame.end()) {
        message.header.capture_time_ns = it->second;
        capture_ns_of_frame.erase(it);
      }
      auto wire = dds::ToWire(message);
      skeletons_writer.WriteStamped(*wire);
      if (recorder.is_open())
        recorder.Append(frame.frame_id, message.header.capture_time_ns, wire->header.send_time_ns, message.persons);
      // Capture (edge clock) to publish (this clock): across hosts this needs synchronised clocks.
      if (message.header.capture_time_ns > 0)
        end_to_end.Add((wire->header.send_time_ns - message.header.capture_time_ns) / 1e6);
      ++summary.frames;
      summary.complete_frames += frame.complete;
      if (fitter) {
        // Frame t - 1's parts have had a frame period to arrive: fit it, keep frame t waiting.
        submit_pending_fit();
        fit_pending.emplace(frame.frame_id, message.persons);
      }
    }
  };

  while (!stop) {
    if (options_.expected_frames >= 0 && assembler.last_assembled() >= options_.expected_frames - 1) break;
    const auto now = Clock::now();
    if (any_sample && now - last_sample > std::chrono::duration<double>(options_.idle_timeout_s)) break;
    if (!any_sample && now - start > std::chrono::duration<double>(options_.idle_timeout_s * 6)) break;
    auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(100));
    if (const auto deadline = assembler.NextDeadline())
      wait = std::max(std::chrono::nanoseconds(0), std::min(wait, std::chrono::nanoseconds(*deadline - now)));
    waitset.Wait(wait);
    detections_reader.Take([&](const tcap_BodyDetections& sample, const dds_sample_info_t&) {
      try {
        dds::DetectionsMessage message = dds::FromWire(sample);
        // An edge of another backend (or a mis-set rig): its joints are not this layout's.
        if (FindLayout(message.layout) != &layout) throw dds::MalformedSample("detections in layout " + message.layout);
        const int64_t capture_ns = message.header.capture_time_ns;
        const int64_t frame_id = static_cast<int64_t>(message.header.frame_id);
        const int camera = message.header.camera_id;
        if (!message.view.tau_person_ids.empty()) ++summary.views_with_tau;
        if (recorder.is_open() && camera >= 0 && camera < static_cast<int>(cameras_.size()) &&
            frame_id > assembler.last_assembled())
          recorder.Append(camera, frame_id, capture_ns, message.header.send_time_ns, message.view);
        const SampleVerdict verdict = assembler.Add(camera, frame_id, std::move(message.view), Clock::now());
        if (verdict == SampleVerdict::kBadCamera) ++summary.malformed;  // no camera to count it against
        if (verdict == SampleVerdict::kAccepted) {
          auto [it, inserted] = capture_ns_of_frame.emplace(frame_id, capture_ns);
          if (!inserted) it->second = std::min(it->second, capture_ns);
        }
      } catch (const dds::MalformedSample&) {
        ++summary.malformed;
      }
      any_sample = true;
      last_sample = Clock::now();
    });
    take_parts();
    summary.max_pending_frames = std::max(summary.max_pending_frames, assembler.pending_frames());
    process(assembler.Poll(Clock::now()));
    if (exporter) export_health();
    if (Clock::now() >= next_health) {
      report_health();
      next_health += std::chrono::seconds(1);
    }
  }
  process(assembler.Flush());
  take_parts();
  if (fit_pending) {
    // The last frame's parts come one round trip after its skeletons (synchronous mode).
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double, std::milli>(options_.final_parts_wait_ms));
    while (Clock::now() < until && !stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      take_parts();
    }
    submit_pending_fit();
  }
  report_health();
  skeletons_writer.WaitForAcks(std::chrono::milliseconds(2000));
  take_parts();  // parts still arriving are recorded (and counted as after the fit)
  if (fitter) {
    const FitStats f = fitter->Finish();
    summary.smpl_frames = f.frames;
    summary.fitted_bodies = f.bodies;
    summary.fit_hand_views = f.hand_views;
    summary.fit_face_views = f.face_views;
    summary.fit_failures = f.failures;
    summary.fit_p50_ms = f.fit_p50_ms;
    summary.fit_max_ms = f.fit_max_ms;
    summary.masks_published = masks_published;
    summary.masks_dumped = masks_dumped;
    const LatencySummary m = mask_latency.Summary();
    summary.mask_p50_ms = m.p50;
    summary.mask_max_ms = m.max;
    // The last frame's masks go to edges that may still be running (or gone: best effort).
    if (masks_writer) masks_writer->WaitForAcks(std::chrono::milliseconds(200));
  }
  recorder.Close();
  summary.cameras = assembler.delivery();
  const LatencySummary p = processing.Summary();
  summary.processing_p50_ms = p.p50;
  summary.processing_p99_ms = p.p99;
  summary.processing_max_ms = p.max;
  const LatencySummary e = end_to_end.Summary();
  summary.end_to_end_p50_ms = e.p50;
  summary.end_to_end_p90_ms = e.p90;
  summary.end_to_end_p99_ms = e.p99;
  summary.end_to_end_max_ms = e.max;
  return summary;
}

}  // namespace tcap
