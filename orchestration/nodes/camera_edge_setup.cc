#include "orchestration/nodes/camera_edge_setup.h"

#include <filesystem>
#include <stdexcept>

namespace tcap {

void CameraNetworks::Validate() const {
  if (body_model != "256" && body_model != "384x640")
    throw std::invalid_argument("--body-model must be 256 or 384x640, not '" + body_model + "'");
  if (body_layout != "COCO17" && body_layout != "BODY25")
    throw std::invalid_argument("--body-layout must be COCO17 or BODY25, not '" + body_layout + "'");
  if (search_interval < 1) throw std::invalid_argument("--search-interval must be >= 1");
}

CameraEdgeSources OpenCameraEdge(const Camera& camera, int index, std::unique_ptr<FrameSource> frames,
                                 const CameraNetworks& networks, bool with_parts, std::ostream& log) {
  networks.Validate();
  if (networks.models.empty() || !std::filesystem::is_directory(networks.models))
    throw std::runtime_error("--models '" + networks.models +
                             "' is not a folder: give the folder tcap models import wrote (build/models)");
  if (with_parts && networks.body_layout != "BODY25")
    throw std::invalid_argument("--parts on camera input needs --body-layout BODY25 (the hand and head RoIs use its joints)");
  MoveNetBodyOptions body;
  body.model_dir = networks.models;
  body.model = "movenet-multipose-" + networks.body_model;
  body.layout = networks.body_layout;
  CameraEdgeSources sources;
  sources.detections = std::make_unique<CameraDetectionSource>(std::move(frames),
                                                               std::make_unique<MoveNetBodyDetector>(body), camera, log);
  if (!with_parts) return sources;
  CameraPartOptions parts;
  parts.hand.model_dir = networks.models;
  parts.hand.hands = networks.hand_model;
  parts.hand.palm_detector = networks.palm_detector;
  parts.hand.palm_model = networks.palm_model;
  parts.hand.track = parts.face.track = networks.track;
  parts.hand.tracking.search_interval = parts.face.hog_search_interval = networks.search_interval;
  sources.parts = std::make_unique<CameraPartSource>(*sources.detections, index, parts);
  return sources;
}

}  // namespace tcap
