#include "edge/node/edge_pipeline.h"

#include <stdexcept>
#include <string>

#include "common/body_model/builtin_model.h"

namespace tcap {

void EdgePipelineOptions::Validate() const {
  if (camera_index < 0) throw std::invalid_argument("EdgePipelineOptions: camera_index must be >= 0");
  if (!(association_max_pixels > 0))
    throw std::invalid_argument("EdgePipelineOptions: association_max_pixels must be > 0");
  bootstrap.Validate();
}

EdgePipeline::EdgePipeline(EdgePipelineOptions options, Camera camera, std::unique_ptr<DetectionSource> detections,
                           std::unique_ptr<PartSource> parts)
    : options_(std::move(options)), camera_(std::move(camera)), detections_(std::move(detections)),
      parts_(std::move(parts)) {
  options_.Validate();
  if (!detections_) throw std::invalid_argument("EdgePipeline: no detection source");
  if (options_.parts != PartMode::kOff && !parts_)
    throw std::invalid_argument("EdgePipeline: part mode " + std::string(PartModeName(options_.parts)) +
                                " needs a part source");
  if (bootstrapping())
    bootstrapper_.emplace(options_.hand_model ? *options_.hand_model : BuiltinBodyModel(), options_.bootstrap);
}

std::optional<ViewDetections> EdgePipeline::Detect(int frame) {
  std::optional<ViewDetections> view = detections_->Detect(frame);
  if (view && bootstrapping()) detected_[frame] = *view;
  return view;
}

void EdgePipeline::AddSkeletons(int64_t frame, std::vector<Skeleton3D> people) {
  if (bootstrapping()) skeletons_[frame] = std::move(people);
}

std::optional<std::vector<PartObservation>> EdgePipeline::Bootstrap(int frame) {
  if (!bootstrapping()) throw std::logic_error("EdgePipeline::Bootstrap: part mode is off");
  // Only frames f - 2 (pipelined) and later are needed from here on: older skeletons and
  // detections go (a live camera would otherwise keep them all).
  skeletons_.erase(skeletons_.begin(), skeletons_.lower_bound(static_cast<int64_t>(frame) - 2));
  detected_.erase(detected_.begin(), detected_.lower_bound(static_cast<int64_t>(frame) - 2));
  const auto people =
      EdgePeopleForFrame(options_.parts, camera_, frame, skeletons_, detected_, options_.association_max_pixels);
  if (!people) return std::nullopt;
  return BootstrapEdgeFrame(*bootstrapper_, camera_, options_.camera_index, frame, *people, *parts_);
}

}  // namespace tcap
