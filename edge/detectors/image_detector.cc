#include "edge/detectors/image_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "edge/detectors/hand_backends.h"
#include "edge/detectors/movenet_body_detector.h"
#include "common/metrics/stopwatch.h"

namespace tcap {
namespace {

using Clock = std::chrono::steady_clock;

/// Adds the milliseconds since construction to `*sink` when destroyed.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* sink) : sink_(sink), start_(Clock::now()) {}
  ~ScopedTimer() { *sink_ += MillisecondsSince(start_); }

 private:
  double* sink_;
  Clock::time_point start_;
};

// A hand proposal before duplicates are removed.
struct Proposal {
  int person = 0;
  Eigen::Vector2d anchor;  // the wrist whose RoI found it
  ImageHand hand;
};

/// One Detect call's frame, options and timings, which its steps share.
struct DetectCall {
  const ViewFrame& frame;
  const ImageDetectorOptions& options;
  DetectorTimings& t;
};

/// The palm detector's boxes centred in `roi`, turned along `forearm` where their own turn is
/// unknown; where the palm search found nothing, the RoI itself (not where the search was not due).
std::vector<DetectedBox> HandBoxes(const DetectCall& call, HandBackends& hands, const PixelBox& roi,
                                   std::optional<double> forearm) {
  const ImageDetectorOptions& options = call.options;
  std::vector<DetectedBox> boxes;
  {
    double untimed = 0;  // without the palm detector, the RoI (or a tracked box) costs nothing
    ScopedTimer timer(options.hand.palm_detector ? &call.t.palm_ms : &untimed);
    for (DetectedBox& found : hands.detector.Detect(call.frame, roi)) {
      if (!roi.Contains(found.box.Centre())) continue;
      if (!found.angle) found.angle = forearm;
      boxes.push_back(found);
    }
  }
  if (boxes.empty() && options.hand.palm_detector && options.fallback_to_roi && hands.detector.SearchedLastRoi())
    boxes.push_back({roi, 0.0, forearm});
  return boxes;
}

/// The hand in `box` of the `left` (or right) wrist's RoI: keypoints, presence, side (the
/// RoI's unless the network is sure of the other) and pose fit; nothing below min_hand_score.
std::optional<ImageHand> MeasureHand(const DetectCall& call, HandBackends& hands, const DetectedBox& box, bool left) {
  const HandBackendOptions& options = call.options.hand;
  ImageHand hand;
  hand.box = box.box;
  hand.palm_score = box.score;
  {
    ScopedTimer timer(&call.t.hand_landmark_ms);
    hand.keypoints = hands.keypoints.DetectInBox(call.frame, box);
    const HandLandmarks landmarks = hands.network.Run(call.frame, hand.box);  // cached passes
    hand.hand_score = landmarks.score;
    hand.right_hand_probability = landmarks.right_hand;
  }
  if (hand.hand_score < options.min_hand_score) return std::nullopt;
  const double side_probability = left ? 1 - hand.right_hand_probability : hand.right_hand_probability;
  const bool is_left = side_probability < options.min_side_probability ? !left : left;
  hand.side = is_left ? BodyPart::kLeftHand : BodyPart::kRightHand;
  {
    ScopedTimer timer(&call.t.hand_fit_ms);
    hand.regression = hands.regressor.Regress(call.frame, hand.box, hand.side);
  }
  return hand;
}

/// The hands found around one wrist (`left` or right) of person `index`; sets its hand RoI.
void ProposeHands(const DetectCall& call, HandBackends& hands, int index, bool left, ImagePerson* person,
                  std::vector<Proposal>* proposals) {
  const ImageDetectorOptions& options = call.options;
  Eigen::Vector2d wrist;
  const std::optional<PixelBox> roi = HandRoiOf(person->body.keypoints, left, options.rois, &wrist);
  person->hand_rois[left ? 0 : 1] = roi;
  if (!roi) return;
  // The RoI itself as a crop (the fallback, or the box without the palm detector) is
  // turned along the forearm, elbow -> wrist, where the fingers most likely point (as
  // MediaPipe crops a hand from the pose): one pass instead of upright + turned.
  const Eigen::Vector3d elbow = person->body.keypoints.col(left ? 7 : 8);
  const std::optional<double> forearm =
      elbow.z() >= options.rois.min_keypoint_score ? AngleToUpright(wrist - elbow.head<2>()) : std::nullopt;
  for (const DetectedBox& box : HandBoxes(call, hands, *roi, forearm)) {
    std::optional<ImageHand> hand = MeasureHand(call, hands, box, left);
    if (hand) proposals->push_back(Proposal{index, wrist, std::move(*hand)});
  }
}

/// Step 4: of overlapping boxes, the one whose RoI wrist is nearest the hand's wrist, given to
/// its person.
void KeepNearestWrists(std::vector<Proposal> proposals, double nms_iou, std::vector<ImagePerson>* people) {
  auto wrist_distance = [](const Proposal& p) { return (p.hand.keypoints.col(0).head<2>() - p.anchor).norm(); };
  std::sort(proposals.begin(), proposals.end(),
            [&](const Proposal& a, const Proposal& b) { return wrist_distance(a) < wrist_distance(b); });
  std::vector<const Proposal*> kept;
  for (const Proposal& p : proposals) {
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Proposal* k) {
      return IntersectionOverUnion(k->hand.box, p.hand.box) > nms_iou;
    });
    if (!duplicate) kept.push_back(&p);
  }
  for (const Proposal* p : kept) (*people)[p->person].hands.push_back(p->hand);
}

}  // namespace

void ImageDetectorOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument("ImageDetectorOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (body != "256" && body != "384x640")
    throw std::invalid_argument("ImageDetectorOptions.body must be \"256\" or \"384x640\", got \"" + body + "\"");
  HandOptions().Validate();
  rois.Validate();
  if (!(hand_nms_iou > 0 && hand_nms_iou <= 1))
    throw std::invalid_argument("ImageDetectorOptions.hand_nms_iou must be in (0, 1]");
  if (faces) face.Validate();
}

HandBackendOptions ImageDetectorOptions::HandOptions() const {
  HandBackendOptions h = hand;
  h.model_dir = model_dir;
  return h;
}

struct ImageDetector::Impl {
  MoveNetBodyDetector body;
  HandBackends hands;
  std::unique_ptr<DlibFaceLandmarkDetector> faces;
  int calls = 0;  // the frame number of each call: the hand network caches per frame

  static MoveNetBodyOptions Body(const ImageDetectorOptions& o) {
    MoveNetBodyOptions b;
    b.model_dir = o.model_dir;
    b.model = o.BodyModel();
    return b;
  }
  explicit Impl(const ImageDetectorOptions& o)
      : body(Body(o)),
        hands(o.HandOptions()),
        faces(o.faces ? std::make_unique<DlibFaceLandmarkDetector>(o.face) : nullptr) {}
};

// A missing model folder is named by the first network loaded (NetworkModel, with the fix).
ImageDetector::ImageDetector(ImageDetectorOptions options)
    : options_((options.Validate(), std::move(options))), impl_(std::make_unique<Impl>(options_)) {}

ImageDetector::~ImageDetector() = default;

ImageDetections ImageDetector::Detect(const cv::Mat& input) {
  ImageDetections out;
  DetectorTimings& t = out.timings;
  const Clock::time_point start = Clock::now();
  const ViewFrame frame{impl_->calls++, 0, &input};
  const int hand_passes_before = impl_->hands.network.forward_count();
  const int palm_passes_before = impl_->hands.detector.searched_rois();
  const cv::Mat image = ColorImage(frame, "ImageDetector");

  BodyDetections bodies;
  {
    ScopedTimer timer(&t.body_ms);
    bodies = impl_->body.Detect(image);
  }

  const DetectCall call{frame, options_, t};
  std::vector<Proposal> proposals;
  for (size_t i = 0; i < bodies.people.size(); ++i) {
    ImagePerson person;
    person.body = bodies.people[i];
    for (const bool left : {true, false})
      ProposeHands(call, impl_->hands, static_cast<int>(i), left, &person, &proposals);
    person.head_roi = HeadRoiOf(person.body.keypoints, options_.rois);
    if (impl_->faces && person.head_roi) {
      ScopedTimer timer(&t.face_ms);
      person.face = impl_->faces->Detect(frame, *person.head_roi);
    }
    out.people.push_back(std::move(person));
  }

  KeepNearestWrists(std::move(proposals), options_.hand_nms_iou, &out.people);
  t.total_ms = MillisecondsSince(start);
  t.hand_passes = impl_->hands.network.forward_count() - hand_passes_before;
  t.palm_passes = options_.hand.palm_detector ? impl_->hands.detector.searched_rois() - palm_passes_before : 0;
  return out;
}

}  // namespace tcap
