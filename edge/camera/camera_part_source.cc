#include "edge/camera/camera_part_source.h"


namespace tcap {

void CameraPartOptions::Validate() const {
  hand.Validate();
  face.Validate();
}

struct CameraPartSource::Networks {
  HandBackends hands;
  DlibFaceLandmarkDetector faces;

  explicit Networks(const CameraPartOptions& o) : hands(o.hand), faces(o.face) {}
};

namespace {
const CameraPartOptions& Checked(const CameraPartOptions& o) {
  o.Validate();
  return o;
}
}  // namespace

CameraPartSource::CameraPartSource(const CameraDetectionSource& frames, int camera_index, CameraPartOptions options)
    : frames_(&frames), camera_index_(camera_index), networks_(std::make_unique<Networks>(Checked(options))) {}

CameraPartSource::~CameraPartSource() = default;

CameraPartTracking CameraPartSource::tracking() const {
  const TrackedHandDetector& hands = networks_->hands.detector;
  return {hands.tracked_rois(), hands.searched_rois(), hands.skipped_rois(), networks_->faces.tracked_faces(),
          networks_->faces.hog_runs()};
}

std::optional<PartBackends> CameraPartSource::Prepare(int frame, ViewFrame* view) {
  const cv::Mat* image = frames_->Image(frame);
  if (image == nullptr) return std::nullopt;
  view->frame = frame;
  view->view = camera_index_;
  view->image = image;
  return PartBackends{&networks_->hands.detector, &networks_->hands.keypoints, &networks_->hands.regressor, &networks_->faces};
}

}  // namespace tcap
