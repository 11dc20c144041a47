#include "synthetic/total_rig_args.h"

#include <stdexcept>
#include <string>

#include "common/body_model/builtin_model.h"

namespace tcap {

TotalWorldOptions TotalWorldOptionsFor(const SyntheticTotalArgs& args) {
  if (args.cameras < 0) throw std::invalid_argument("synthetic total: cameras must be >= 0");
  TotalWorldOptions o;
  o.scenario = args.scenario;
  o.frame_count = args.frames;
  o.fps = args.fps;
  o.seed = args.seed;
  o.rig.camera_count = args.cameras;
  o.Validate();
  return o;
}

std::vector<Camera> SyntheticTotalCameras(const SyntheticTotalArgs& args) {
  return TotalWorld(BuiltinBodyModel(), TotalWorldOptionsFor(args)).cameras();
}

SyntheticTotalSource::SyntheticTotalSource(const SyntheticTotalArgs& args, int camera)
    : camera_(camera), world_(std::make_unique<TotalWorld>(BuiltinBodyModel(), TotalWorldOptionsFor(args))) {
  const int count = static_cast<int>(world_->cameras().size());
  if (camera < 0 || camera >= count)
    throw std::invalid_argument("synthetic total: camera " + std::to_string(camera) + " outside 0.." +
                                std::to_string(count - 1));
  detections_.reserve(args.frames);
  view_parts_.reserve(args.frames);
  for (int t = 0; t < world_->frame_count(); ++t) {
    TotalFrame frame = world_->Frame(t);
    detections_.push_back(std::move(frame.detections[camera]));
    view_parts_.push_back(std::move(frame.view_parts[camera]));
  }
  backends_ = std::make_unique<SyntheticPartBackends>(world_->options().part_errors, SyntheticHandDetectorErrors{},
                                                      world_->options().seed);
}

std::optional<PartBackends> SyntheticTotalSource::Prepare(int frame, ViewFrame* view) {
  if (frame < 0 || frame >= static_cast<int>(view_parts_.size())) return std::nullopt;
  backends_->scene.SetView(frame, camera_, &view_parts_[frame]);
  if (view) *view = ViewFrame{frame, camera_, nullptr};
  return backends_->Backends();
}

}  // namespace tcap
