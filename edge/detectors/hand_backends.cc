#include "edge/detectors/hand_backends.h"

#include <stdexcept>

#include "common/body_model/builtin_model.h"

namespace tcap {
namespace {

PalmDetectorOptions PalmOptions(const HandBackendOptions& o) {
  o.Validate();
  PalmDetectorOptions p;
  p.model_dir = o.model_dir;
  p.model = o.palm_model;
  return p;
}

HandLandmarkOptions NetworkOptions(const HandBackendOptions& o) {
  HandLandmarkOptions h;
  h.model_dir = o.model_dir;
  h.model = "handlandmark-" + o.hands;
  h.rotation_pass = o.rotation_pass;
  h.track = o.track;
  return h;
}

HandRegressorOptions RegressorOptions(const HandBackendOptions& o) {
  HandRegressorOptions r;
  r.min_hand_score = o.min_hand_score;
  r.min_side_probability = o.min_side_probability;
  return r;
}

HandTrackingOptions TrackingOptions(const HandBackendOptions& o) {
  HandTrackingOptions t = o.tracking;
  if (!o.track) t.search_interval = 1;
  return t;
}

}  // namespace

std::vector<DetectedBox> WholeRoiHandDetector::Detect(const ViewFrame&, const PixelBox& roi) {
  if (!(roi.width > 0 && roi.height > 0)) return {};
  return {{roi, 0.0, std::nullopt}};
}

void HandBackendOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument("HandBackendOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (hands != "full" && hands != "lite")
    throw std::invalid_argument("HandBackendOptions.hands must be \"full\" or \"lite\", got \"" + hands + "\"");
  if (palm_model != "handdetect" && palm_model != "handdetect-192" && palm_model != "handdetect-128")
    throw std::invalid_argument("HandBackendOptions.palm_model must be handdetect, handdetect-192 or handdetect-128, got \"" +
                                palm_model + "\"");
  if (!(min_hand_score >= 0 && min_hand_score <= 1))
    throw std::invalid_argument("HandBackendOptions.min_hand_score must be in [0, 1]");
  if (!(min_side_probability >= 0 && min_side_probability <= 0.5))
    throw std::invalid_argument("HandBackendOptions.min_side_probability must be in [0, 0.5]");
  tracking.Validate();
}

HandBackends::HandBackends(const HandBackendOptions& options)
    : palms(PalmOptions(options)),
      network(NetworkOptions(options)),
      detector(options.palm_detector ? static_cast<HandDetector&>(palms) : whole_roi, network, TrackingOptions(options)),
      keypoints(network, HandKeypointOptions{options.min_hand_score}),
      regressor(network, BuiltinBodyModel(), RegressorOptions(options)) {}

}  // namespace tcap
