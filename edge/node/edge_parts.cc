#include "edge/node/edge_parts.h"

#include "edge/bootstrap/local_association.h"

namespace tcap {

std::string_view PartModeName(PartMode mode) {
  switch (mode) {
    case PartMode::kOff: return "off";
    case PartMode::kSynchronous: return "sync";
    case PartMode::kPipelined: return "pipelined";
  }
  return "off";
}

std::optional<PartMode> ParsePartMode(std::string_view name) {
  for (PartMode m : {PartMode::kOff, PartMode::kSynchronous, PartMode::kPipelined})
    if (PartModeName(m) == name) return m;
  return std::nullopt;
}

DetectionHistory DetectionHistoryOf(const std::vector<ViewDetections>& frames) {
  DetectionHistory history;
  for (size_t f = 0; f < frames.size(); ++f) history.emplace(static_cast<int64_t>(f), frames[f]);
  return history;
}

std::optional<std::vector<PersonInView>> EdgePeopleForFrame(PartMode mode, const Camera& camera, int64_t frame,
                                                            const SkeletonHistory& skeletons,
                                                            const DetectionHistory& detections, double max_pixels) {
  auto associated = [&](int64_t f) -> std::optional<std::vector<PersonInView>> {
    const auto it = skeletons.find(f);
    const auto view = detections.find(f);
    if (it == skeletons.end() || view == detections.end()) return std::nullopt;
    return AssociateInView(camera, it->second, view->second, max_pixels);
  };
  switch (mode) {
    case PartMode::kOff: return std::nullopt;
    case PartMode::kSynchronous: return associated(frame);
    case PartMode::kPipelined: {
      auto last = associated(frame - 1);
      if (!last) return std::nullopt;
      const auto before = associated(frame - 2);
      return PredictPeople(*last, before ? *before : std::vector<PersonInView>{});
    }
  }
  return std::nullopt;
}

std::vector<PartObservation> BootstrapEdgeFrame(const PartBootstrapper& bootstrapper, const Camera& camera, int view,
                                                int frame, const std::vector<PersonInView>& people, PartSource& source,
                                                BootstrapStats* stats) {
  ViewFrame view_frame{frame, view, nullptr};
  const std::optional<PartBackends> backends = source.Prepare(frame, &view_frame);
  if (!backends) return {};
  return bootstrapper.Run(camera, view_frame, people, *backends, stats);
}

}  // namespace tcap
