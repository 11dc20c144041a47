#include "fusion/viewer/live_viewer.h"

namespace tcap::viewer {
namespace {

std::vector<ViewerCamera> Frusta(const std::vector<Camera>& cameras) {
  std::vector<ViewerCamera> out;
  for (const Camera& camera : cameras) out.push_back(CameraFrustum(camera));
  return out;
}

/// Weight of the newest frame interval in the smoothed rate: about the last 10 frames.
constexpr double kRateSmoothing = 0.1;

}  // namespace

LiveViewer::LiveViewer(const ViewerServerOptions& options, const std::vector<Camera>& cameras, const BodyModel& model,
                       std::string node_name)
    : model_(model),
      server_(options, SceneJson(Frusta(cameras), model.data().faces, 0, 0, 0)),
      node_name_(std::move(node_name)) {}

void LiveViewer::ShowFrame(int64_t frame, const std::vector<Skeleton3D>& skeletons, double latency_ms) {
  const auto now = std::chrono::steady_clock::now();
  if (last_frame_.time_since_epoch().count() != 0) {
    const double seconds = std::chrono::duration<double>(now - last_frame_).count();
    // Smoothing the interval, not its inverse: frames that arrive in bursts would overstate the rate.
    interval_s_ = interval_s_ < 0 ? seconds : (1 - kRateSmoothing) * interval_s_ + kRateSmoothing * seconds;
  }
  last_frame_ = now;
  // The network loop calls this every frame: with no browser connected there is nothing to
  // build (the meshes alone are thousands of numbers per person).
  if (server_.clients() == 0) return;
  std::vector<ViewerPerson> people = ViewerPeople(skeletons, {}, model_);
  {
    std::lock_guard lock(mutex_);
    for (ViewerPerson& person : people)
      for (const ViewerPerson& fit : fits_) {
        if (fit.id != person.id) continue;
        person.vertices = fit.vertices;
        if (fit.keypoints.cols() > person.keypoints.cols()) person.keypoints = fit.keypoints;
      }
  }
  const double fps = interval_s_ > 0 ? 1 / interval_s_ : -1;
  server_.Broadcast(FrameJson(static_cast<int>(frame), people, {{node_name_, latency_ms, fps}}));
}

void LiveViewer::SetFits(const std::vector<FittedPerson>& fitted) {
  std::vector<ViewerPerson> posed = ViewerPeople({}, fitted, model_);
  std::lock_guard lock(mutex_);
  fits_ = std::move(posed);
}

}  // namespace tcap::viewer
