#pragma once
/// @file The fusion node's body fitting off the network loop: frames (skeletons and the
/// part observations received for them) are queued and fitted in order on one worker
/// thread by the rig's FusionPipeline, each result written as `<out>/smpl/NNNNNN.json`.
/// The network loop never waits for a fit, so a slow fit delays the SMPL-X files, not the
/// skeletons.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/metrics/latency.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "fusion/pipeline/fusion_pipeline.h"

namespace tcap {

/// What the fits did.
struct FitStats {
  int64_t frames = 0;      ///< frames fitted and written
  int64_t bodies = 0;      ///< people fitted (sum over frames)
  int64_t hand_views = 0;  ///< FittedBody::hand_views, summed: hand observations the fits used
  int64_t face_views = 0;  ///< FittedBody::face_views, summed
  int64_t failures = 0;    ///< frames whose fit or write threw (nothing written for them)
  std::string last_error;  ///< the last failure's message
  double fit_p50_ms = 0, fit_max_ms = 0;  ///< per frame, fit + write
};

/// Called on the worker thread after each frame's fit (once its SMPL-X file is written);
/// the fusion node publishes the frame's visibility masks from it (feedback). What it
/// throws counts as the frame's failure.
using FitListener = std::function<void(const FittedFrame& fitted)>;

/// Adds one fitted frame's counts to `stats` (frames, bodies, hand and face views).
void CountFit(const FittedFrame& fitted, FitStats* stats);

/// One worker thread fitting submitted frames in submission order.
class FitWorker {
 public:
  /// `pipeline` (built with fit) must outlive the worker; only the worker calls its Fit.
  /// `listener` (may be empty) is called after every successful fit. Starts the thread.
  FitWorker(FusionPipeline& pipeline, std::string out_dir, FitListener listener = {});
  /// Finish()es.
  ~FitWorker();
  FitWorker(const FitWorker&) = delete;
  FitWorker& operator=(const FitWorker&) = delete;

  /// Queues frame `frame` with its skeletons and the part observations for it.
  void Submit(int64_t frame, std::vector<Skeleton3D> skeletons, std::vector<PartObservation> parts);
  /// Frames queued and not yet fitted.
  size_t backlog() const;
  /// Fits everything still queued, stops the thread and returns the totals. Idempotent.
  FitStats Finish();

 private:
  struct Job {
    int64_t frame = 0;
    std::vector<Skeleton3D> skeletons;
    std::vector<PartObservation> parts;
  };
  void Work();

  FusionPipeline* pipeline_;
  std::string out_dir_;
  FitListener listener_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> queue_;
  bool closing_ = false;
  FitStats stats_;  ///< counts; fit_p50_ms and fit_max_ms are filled in by Finish()
  LatencyWindow latency_{100000};  ///< per frame, fit + write; the worker's own
  std::thread thread_;
};

}  // namespace tcap
