#pragma once
/// @file Everything the edge's networks find in one image, without a 3D skeleton: the
/// single-image form of the edge pipeline (Zhang et al., ICCV 2021, Sections 4.1-4.2) used
/// by `tcap detect` and `tcap bench detectors`.
///
///  1. Bodies: MoveNet MultiPose (movenet_body_detector.h), COCO-17, image pixels.
///  2. Per person, RoIs from the 2D body (person_rois.h): one per confident wrist, one for
///     the head.
///  3. Hands: the palm detector in each hand RoI (palm_hand_detector.h), or, for a hand the
///     last call found there, its box from its landmarks (hand.track, hand_tracking.h);
///     boxes whose centre falls outside the RoI belong to another hand and are skipped. Where no
///     palm is found, the RoI itself is tried (fallback_to_roi); with palm_detector off
///     the RoI is the box where no hand is tracked. Each box runs the hand
///     landmark network (hand_landmark_network.h, one network shared by the keypoint
///     detector and the pose regressor, so one set of forward passes per box) -> 21
///     keypoints and a hand pose fit; boxes whose hand presence is below min_hand_score
///     are dropped.
///  4. Duplicates: a hand seen from two RoIs (both wrists of a person, or two people whose
///     hands meet) gives overlapping boxes; of boxes overlapping by IoU > hand_nms_iou
///     the one whose RoI wrist lies nearest the hand's detected wrist (landmark 0) is kept.
///  5. Chirality: the side of the wrist whose RoI found the hand, overruled by the
///     network's handedness where it gives that side less than min_side_probability.
///  6. Faces: dlib's HOG + 68-landmark predictor in the head RoI (dlib_face_detector.h).
///
/// Each call records the milliseconds spent per network.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "edge/detectors/dlib_face_detector.h"
#include "edge/detectors/hand_backends.h"
#include "edge/detectors/movenet_decoder.h"
#include "edge/detectors/person_rois.h"

namespace cv {
class Mat;
}

namespace tcap {

/// Which networks run and how.
struct ImageDetectorOptions {
  std::string model_dir;      ///< the folder tcap models import wrote (required)
  std::string body = "256";   ///< MoveNet input: "256" or "384x640" (16:9 frames; about twice the time)
  /// The hand backends (their model_dir is this model_dir): network size, palm detector
  /// (off: the RoI itself is the hand box), the turned second pass, and tracking from one
  /// call to the next as from frame to frame of a video (off: every call is a first frame).
  /// min_hand_score drops boxes below it; handedness below min_side_probability for the
  /// wrist's side flips the side (step 5).
  HandBackendOptions hand;
  bool faces = true;          ///< run the dlib face backend
  PersonRoiOptions rois;
  bool fallback_to_roi = true;       ///< try the hand RoI itself where the palm detector finds nothing
  double hand_nms_iou = 0.5;         ///< duplicate hand boxes (step 4)
  DlibFaceOptions face;
  /// The ONNX model names the options select.
  std::string BodyModel() const { return "movenet-multipose-" + body; }
  std::string HandModel() const { return "handlandmark-" + hand.hands; }
  /// `hand` with this model_dir (HandBackends).
  HandBackendOptions HandOptions() const;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// Milliseconds spent per network in one call.
struct DetectorTimings {
  double body_ms = 0;            ///< MoveNet (letterbox, forward, decoding)
  double palm_ms = 0;            ///< palm detector (or tracked boxes), every hand RoI
  double hand_landmark_ms = 0;   ///< hand landmark network, every hand box (both passes)
  double hand_fit_ms = 0;        ///< hand pose fit to the body model's hand
  double face_ms = 0;            ///< dlib HOG + shape predictor, every head RoI
  double total_ms = 0;           ///< the whole call
  int palm_passes = 0;           ///< palm detector forward passes (RoIs searched)
  int hand_passes = 0;           ///< hand landmark network forward passes
};

/// One hand.
struct ImageHand {
  BodyPart side = BodyPart::kLeftHand;  ///< chirality (step 5)
  PixelBox box;                         ///< RoI_beta: the palm detector's box, or the RoI (fallback)
  double palm_score = 0;                ///< 0 for a fallback box; a tracked box: the last presence score
  Eigen::Matrix3Xd keypoints;           ///< 3 x 21, image pixels x, y, confidence
  HandRegression regression;            ///< zero where the regressor rejected the crop
  double hand_score = 0;                ///< hand presence probability
  double right_hand_probability = 0.5;  ///< the network's handedness
};

/// One person.
struct ImagePerson {
  MoveNetPerson body;  ///< image pixels
  std::optional<PixelBox> hand_rois[2];  ///< [0] left wrist, [1] right wrist
  std::optional<PixelBox> head_roi;
  std::vector<ImageHand> hands;
  std::optional<FaceDetection> face;
};

/// Everything found in one image.
struct ImageDetections {
  std::vector<ImagePerson> people;
  DetectorTimings timings;
};

/// Loads every network once (MoveNet, palm, hand landmarks, dlib) and runs them on images.
/// Not thread safe: one instance per thread.
class ImageDetector {
 public:
  /// @throws std::invalid_argument for invalid options; std::runtime_error for a missing
  /// model folder or model, naming it and the fix.
  explicit ImageDetector(ImageDetectorOptions options);
  ~ImageDetector();

  /// @throws std::invalid_argument for an empty image or one that is not 8-bit 1 or 3 channel.
  ImageDetections Detect(const cv::Mat& image);

  const ImageDetectorOptions& options() const { return options_; }

 private:
  struct Impl;
  ImageDetectorOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcap
