#include "fusion/feedback/feedback_loop.h"

#include <chrono>

#include "fusion/feedback/render_occupancy.h"

namespace tcap {
namespace {

double Ms(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

FeedbackLoop::FeedbackLoop(const BodyModel& model, std::vector<Camera> cameras, FittingOptions fitting,
                           OccupancyOptions occupancy)
    : model_(model), cameras_(cameras), fitter_(model, std::move(cameras), fitting), occupancy_(occupancy) {
  occupancy_.Validate();
}

std::vector<FittedBody> FeedbackLoop::Update(const std::vector<Skeleton3D>& skeletons,
                                             const std::vector<PartObservation>& parts) {
  auto start = std::chrono::steady_clock::now();
  std::vector<FittedBody> fitted = fitter_.Fit(skeletons, parts);
  fit_ms_ = Ms(start);
  start = std::chrono::steady_clock::now();
  maps_ = RenderOccupancy(model_, cameras_, fitted, occupancy_);
  render_ms_ = Ms(start);
  return fitted;
}

void FeedbackLoop::Attach(FrameDetections* frame) const {
  if (maps_.empty()) return;
  for (size_t v = 0; v < frame->size() && v < maps_.size(); ++v) AttachOccupancy(maps_[v], &(*frame)[v]);
}

}  // namespace tcap
