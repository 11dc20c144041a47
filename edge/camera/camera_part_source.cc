#include "edge/camera/camera_part_source.h"

#include <stdexcept>

#include "edge/detectors/hand_backends.h"

namespace tcap {

void CameraPartOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument("CameraPartOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (hands != "full" && hands != "lite")
    throw std::invalid_argument("CameraPartOptions.hands must be \"full\" or \"lite\", got \"" + hands + "\"");
  face.Validate();
}

struct CameraPartSource::Networks {
  HandBackends hands;
  DlibFaceLandmarkDetector faces;

  static HandBackendOptions Hands(const CameraPartOptions& o) {
    HandBackendOptions h;
    h.model_dir = o.model_dir;
    h.hands = o.hands;
    h.rotation_pass = o.rotation_pass;
    return h;
  }
  explicit Networks(const CameraPartOptions& o) : hands(Hands(o)), faces(o.face) {}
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

std::optional<PartBackends> CameraPartSource::Prepare(int frame, ViewFrame* view) {
  const cv::Mat* image = frames_->Image(frame);
  if (image == nullptr) return std::nullopt;
  view->frame = frame;
  view->view = camera_index_;
  view->image = image;
  return PartBackends{&networks_->hands.palms, &networks_->hands.keypoints, &networks_->hands.regressor, &networks_->faces};
}

}  // namespace tcap
