#pragma once
/// @file The fusion node's live calibration check (calibration/check) on a thread of its
/// own: the network loop hands each fused frame over and goes on, so the check never holds
/// back the skeletons nor delays the reading of the edges' samples. The check is a
/// statistic over windows of frames, so when it falls behind, frames are skipped (counted),
/// not queued without bound.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "calibration/check/calibration_checker.h"
#include "common/metrics/latency.h"

namespace tcap {

/// One worker thread running a CalibrationChecker over submitted frames, in order.
class CheckWorker {
 public:
  /// Frames waiting at most; beyond them a submitted frame is skipped.
  static constexpr size_t kMaxBacklog = 8;

  /// @throws std::invalid_argument as CalibrationChecker. Starts the thread.
  CheckWorker(std::vector<Camera> cameras, CalibrationCheckOptions options);
  /// Finish()es.
  ~CheckWorker();
  CheckWorker(const CheckWorker&) = delete;
  CheckWorker& operator=(const CheckWorker&) = delete;

  /// Queues one fused frame (its views and people), or skips it when kMaxBacklog wait.
  void Submit(int64_t frame_id, FrameDetections views, std::vector<Skeleton3D> people);
  /// The cameras' state after the frames checked so far (a copy).
  std::vector<CameraCheck> Cameras() const;
  /// Time per checked frame (ms).
  LatencySummary Latency() const;
  /// Frames skipped because the check was behind.
  int64_t skipped() const;
  /// Checks what is queued, closes the last window, stops the thread and returns the state.
  /// Idempotent.
  std::vector<CameraCheck> Finish();

 private:
  struct Frame {
    int64_t id;
    FrameDetections views;
    std::vector<Skeleton3D> people;
  };
  void Run();

  CalibrationChecker checker_;  // the worker thread's alone until Finish joins it
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Frame> queue_;
  bool stopping_ = false;
  std::vector<CameraCheck> cameras_;  // snapshot after each frame
  LatencyWindow latency_{100000};
  int64_t skipped_ = 0;
  std::thread thread_;
};

}  // namespace tcap
