#pragma once
/// @file The multi-person 2D body backend on MoveNet MultiPose (movenet_decoder.h): the
/// whole frame letterboxed to the model's input, the raw heads decoded in C++, and the
/// people turned into tcap's per-view detections in the COCO-17 layout (Coco17Layout()),
/// which the layout-generic association consumes.
///
/// MoveNet groups keypoints into people itself (bottom-up, by the person centres), so
/// there are no part affinity fields; the limb scores the association expects are
/// derived from that grouping: candidates of the same decoded person get
/// `same_person_limb_score` for each limb of the layout, all other pairs 0. Association
/// then cannot split or merge MoveNet's people within a view, only match them across views.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "edge/detectors/movenet_decoder.h"
#include "edge/detectors/network_model.h"

namespace tcap {

/// The ONNX output names of the six heads (models/recipes.json names them).
struct MoveNetHeadNames {
  std::string keypoint_heatmap = "heatmap";
  std::string center_heatmap = "center";
  std::string keypoint_regress = "kpt_regress";
  std::string keypoint_offset = "kpt_offset";
  std::string box_scale = "box_scale";
  std::string box_offset = "box_offset";
};

/// The body backend's settings.
struct MoveNetBodyOptions {
  std::string model_dir;  ///< the folder tcap models import wrote (required)
  /// The imported model: one ONNX per input size (movenet-multipose-256, or
  /// movenet-multipose-384x640 for 16:9 frames: more pixels per person, about twice the time).
  std::string model = "movenet-multipose-256";
  MoveNetHeadNames heads;
  MoveNetDecoderOptions decoder;
  /// Keypoints below this score are not reported as candidates.
  double min_keypoint_score = 0.1;
  /// The limb score between candidates of one decoded person (see the file comment).
  double same_person_limb_score = 1.0;
  /// The layout of the detections: "COCO17" (MoveNet's own) or "BODY25" (Body25FromCoco17:
  /// what the body model fit and the hand and head RoIs need).
  std::string layout = "COCO17";
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// What the body backend finds in one frame.
struct BodyDetections {
  ViewDetections detections;          ///< candidates and limb scores in options.layout, image pixels
  std::vector<MoveNetPerson> people;  ///< the decoded people, image pixels
};

/// Detections of people given as 3 x J keypoints (x, y, score) of `layout`: each keypoint
/// scoring at least `min_score` becomes a candidate; limb (A, B) scores `same_person`
/// between the candidates of one person and 0 otherwise.
/// @throws std::invalid_argument for a person whose keypoint count is not the layout's.
ViewDetections GroupedDetections(const std::vector<Eigen::Matrix3Xd>& people, double min_score, double same_person,
                                 const SkeletonLayout& layout = Coco17Layout());

/// The MoveNet body detector. Not thread safe (one network per instance).
class MoveNetBodyDetector {
 public:
  /// @throws std::invalid_argument for invalid options; std::runtime_error for a missing or
  /// corrupt model, or a sidecar without the heads named in options.heads.
  explicit MoveNetBodyDetector(MoveNetBodyOptions options);

  /// The people of `image` (8-bit BGR or grayscale, any size).
  /// @throws std::invalid_argument for an empty image or another type.
  BodyDetections Detect(const cv::Mat& image);

  const MoveNetBodyOptions& options() const { return options_; }
  const NetworkSpec& spec() const { return network_.spec(); }

 private:
  MoveNetBodyOptions options_;
  NetworkModel network_;
};

}  // namespace tcap
