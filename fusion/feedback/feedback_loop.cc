#include "fusion/feedback/feedback_loop.h"

#include <chrono>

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
  std::vector<PosedBody> posed;
  posed.reserve(fitted.size());
  std::vector<OccupantMesh> meshes;
  for (const FittedBody& body : fitted) {
    posed.push_back(model_.Pose(body.params, true));
    meshes.push_back({body.id, &posed.back().vertices, &model_.data().faces});
  }
  maps_.clear();
  for (const Camera& camera : cameras_) maps_.push_back(OccupancyMap::Render(camera, meshes, occupancy_));
  render_ms_ = Ms(start);
  return fitted;
}

void FeedbackLoop::Attach(FrameDetections* frame) const {
  if (maps_.empty()) return;
  for (size_t v = 0; v < frame->size() && v < maps_.size(); ++v) AttachOccupancy(maps_[v], &(*frame)[v]);
}

}  // namespace tcap
