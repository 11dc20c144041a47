#include "fusion/node/fit_worker.h"

#include <chrono>
#include <exception>

#include "fusion/output/smpl_writer.h"
#include "common/metrics/stopwatch.h"

namespace tcap {

void CountFit(const FittedFrame& fitted, FitStats* stats) {
  stats->frames += 1;
  stats->bodies += static_cast<int64_t>(fitted.bodies.size());
  stats->hand_views += fitted.hand_views;
  stats->face_views += fitted.face_views;
}

FitWorker::FitWorker(FusionPipeline& pipeline, std::string out_dir, FitListener listener)
    : pipeline_(&pipeline), out_dir_(std::move(out_dir)), listener_(std::move(listener)) {
  if (!pipeline.options().fit) throw std::invalid_argument("FitWorker: the pipeline was built without fit");
  thread_ = std::thread([this] { Work(); });
}

void FitWorker::Work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) break;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    const auto t0 = std::chrono::steady_clock::now();
    FitStats delta;
    try {
      const FittedFrame fitted = pipeline_->Fit(job.frame, job.skeletons, job.parts);
      WriteSmplFrame(out_dir_, static_cast<int>(job.frame), fitted.people);
      if (listener_) listener_(fitted);
      CountFit(fitted, &delta);
    } catch (const std::exception& e) {
      delta.failures = 1;
      delta.last_error = e.what();
    }
    // Only the worker touches the window; Finish() summarises it once the thread is joined.
    latency_.Add(MillisecondsSince(t0));
    std::lock_guard lock(mutex_);
    stats_.frames += delta.frames;
    stats_.bodies += delta.bodies;
    stats_.hand_views += delta.hand_views;
    stats_.face_views += delta.face_views;
    stats_.failures += delta.failures;
    if (delta.failures) stats_.last_error = delta.last_error;
  }
}

FitWorker::~FitWorker() { Finish(); }

void FitWorker::Submit(int64_t frame, std::vector<Skeleton3D> skeletons, std::vector<PartObservation> parts) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back({frame, std::move(skeletons), std::move(parts)});
  }
  wake_.notify_one();
}

size_t FitWorker::backlog() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

FitStats FitWorker::Finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  const LatencySummary s = latency_.Summary();
  std::lock_guard lock(mutex_);
  stats_.fit_p50_ms = s.p50;
  stats_.fit_max_ms = s.max;
  return stats_;
}

}  // namespace tcap
