#include "edge/detectors/hand_tracking.h"

#include <stdexcept>

namespace tcap {

void HandTrackingOptions::Validate() const {
  if (search_interval < 1) throw std::invalid_argument("HandTrackingOptions.search_interval must be >= 1");
  if (!(roi_overlap > 0 && roi_overlap < 1)) throw std::invalid_argument("HandTrackingOptions.roi_overlap must be in (0, 1)");
}

TrackedHandDetector::TrackedHandDetector(HandDetector& detector, const HandLandmarkNetwork& network,
                                         HandTrackingOptions options)
    : detector_(&detector),
      network_(&network),
      schedule_((options.Validate(), options.search_interval), options.roi_overlap, "HandTrackingOptions") {}

std::vector<DetectedBox> TrackedHandDetector::Detect(const ViewFrame& frame, const PixelBox& roi) {
  last_searched_ = false;
  std::vector<DetectedBox> inside;
  for (const DetectedBox& b : network_->TrackedBoxes(frame))
    if (roi.Contains(b.box.Centre())) inside.push_back(b);
  if (!inside.empty()) {
    ++tracked_rois_;
    return inside;  // TrackedBoxes sorts by score
  }
  if (!schedule_.Due(frame, roi)) {
    ++skipped_rois_;
    return {};
  }
  ++searched_rois_;
  last_searched_ = true;
  schedule_.Searched(frame, roi);
  return detector_->Detect(frame, roi);
}

}  // namespace tcap
