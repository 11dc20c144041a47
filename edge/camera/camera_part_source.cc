#include "edge/camera/camera_part_source.h"

#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "edge/detectors/hand_landmark_keypoints.h"
#include "edge/detectors/hand_landmark_network.h"
#include "edge/detectors/hand_landmark_regressor.h"
#include "edge/detectors/palm_hand_detector.h"

namespace tcap {

void CameraPartOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument("CameraPartOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (hands != "full" && hands != "lite")
    throw std::invalid_argument("CameraPartOptions.hands must be \"full\" or \"lite\", got \"" + hands + "\"");
  face.Validate();
}

struct CameraPartSource::Networks {
  PalmHandDetector palms;
  HandLandmarkNetwork hand_network;
  HandLandmarkKeypointDetector hand_keypoints;
  HandLandmarkPoseRegressor hand_regressor;
  DlibFaceLandmarkDetector faces;

  static PalmDetectorOptions Palm(const CameraPartOptions& o) {
    PalmDetectorOptions p;
    p.model_dir = o.model_dir;
    return p;
  }
  static HandLandmarkOptions Hand(const CameraPartOptions& o) {
    HandLandmarkOptions h;
    h.model_dir = o.model_dir;
    h.model = "handlandmark-" + o.hands;
    h.rotation_pass = o.rotation_pass;
    return h;
  }
  explicit Networks(const CameraPartOptions& o)
      : palms(Palm(o)),
        hand_network(Hand(o)),
        hand_keypoints(hand_network),
        hand_regressor(hand_network, BuiltinBodyModel()),
        faces(o.face) {}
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
  return PartBackends{&networks_->palms, &networks_->hand_keypoints, &networks_->hand_regressor, &networks_->faces};
}

}  // namespace tcap
