#include "fusion/node/check_worker.h"

#include <chrono>
#include <iostream>

#include "common/metrics/stopwatch.h"

namespace tcap {

CheckWorker::CheckWorker(std::vector<Camera> cameras, CalibrationCheckOptions options)
    : checker_(std::move(cameras), std::move(options)), cameras_(checker_.cameras()), thread_([this] { Run(); }) {}

CheckWorker::~CheckWorker() { Finish(); }

void CheckWorker::Submit(int64_t frame_id, FrameDetections views, std::vector<Skeleton3D> people) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    if (queue_.size() >= kMaxBacklog) {
      ++skipped_;
      return;
    }
    queue_.push_back({frame_id, std::move(views), std::move(people)});
  }
  wake_.notify_one();
}

std::vector<CameraCheck> CheckWorker::Cameras() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cameras_;
}

LatencySummary CheckWorker::Latency() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latency_.Summary();
}

int64_t CheckWorker::skipped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_;
}

void CheckWorker::Run() {
  for (;;) {
    Frame frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and everything checked
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    const auto t0 = std::chrono::steady_clock::now();
    checker_.AddFrame(frame.id, frame.views, frame.people);
    const double ms = MillisecondsSince(t0);
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t c = 0; c < cameras_.size(); ++c)
      if (checker_.cameras()[c].moved && !cameras_[c].moved)
        std::cerr << "tcap-fusion: warning: " << DescribeMove(checker_.cameras()[c])
                  << "; recalibrate it (tcap calibrate extrinsics --from-people) or put it back\n";
    cameras_ = checker_.cameras();
    latency_.Add(ms);
  }
}

std::vector<CameraCheck> CheckWorker::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) {
    thread_.join();
    checker_.Finish();
    std::lock_guard<std::mutex> lock(mutex_);
    cameras_ = checker_.cameras();
  }
  return Cameras();
}

}  // namespace tcap
