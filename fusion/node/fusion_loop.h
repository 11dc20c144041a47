#pragma once
/// @file The fusion node's loop (FusionLoop), private to fusion/node: its state and the
/// named steps FusionNode::Run goes through. fusion_loop.cc takes the samples, associates,
/// publishes and fits; fusion_loop_report.cc reports health and sums up the run.

#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "common/dds/convert.h"
#include "common/metrics/latency.h"
#include "common/recording/recording_writer.h"
#include "fusion/export/vmc_sender.h"
#include "fusion/node/check_worker.h"
#include "fusion/node/fit_worker.h"
#include "fusion/node/frame_accounting.h"
#include "fusion/node/fusion_endpoints.h"
#include "fusion/node/fusion_node.h"
#include "fusion/node/health_exporter.h"
#include "fusion/pipeline/fusion_pipeline.h"
#include "fusion/viewer/live_viewer.h"

namespace tcap::fusion_node_internal {

using Clock = std::chrono::steady_clock;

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

}  // namespace tcap::fusion_node_internal
