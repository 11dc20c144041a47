#pragma once
/// @file Part backends over the synthetic total-capture world (TotalFrame::view_parts),
/// with explicit error models on top of the part detectors' (part_detectors.h):
///  - Hand detector: every detectable hand whose box lies at least half inside the RoI is
///    found with probability 1 - miss_rate, as its box jittered by box_jitter (relative);
///    with duplicate_rate a second, shifted box of the same hand; and where two found
///    hands' boxes overlap, with merge_rate one box covering both (as detectors do on
///    hands in contact). Score U(0.5, 0.95).
///  - Keypoint detector (chirality invariant) and regressor (chirality specific): they see
///    the crop's dominant hand, the one whose box overlaps the crop most (IoU, weighted by
///    its visible fraction), and report it as part_detectors.h does; a crop with no hand
///    in it gives no keypoints and a regression of the mean hand.
///  - Face detector: the dominant detectable face of the RoI, its landmarks.
/// Deterministic: the noise of each call derives from the seed, frame, view and crop.

#include <cstdint>
#include <vector>

#include "common/body_model/body_model.h"
#include "synthetic/part_detectors.h"
#include "edge/bootstrap/part_backends.h"

namespace tcap {

/// The hand detector's extra errors.
struct SyntheticHandDetectorErrors {
  double miss_rate = 0.08;
  double duplicate_rate = 0.1;
  double merge_rate = 0.3;
  double box_jitter = 0.06;
  /// @throws std::invalid_argument naming the first out-of-range field.
  void Validate() const;
};

/// The view the synthetic backends look at, and what they share: the parts, the error
/// models and the deterministic noise.
class SyntheticPartScene {
 public:
  SyntheticPartScene(PartDetectorErrorModel errors, SyntheticHandDetectorErrors detector, uint64_t seed);
  /// The parts of the view the next calls look at (borrowed until the next SetView).
  void SetView(int frame, int view, const std::vector<PartInView>* parts);
  /// Index into the view's parts of the dominant hand (or, with `faces`, face) of `crop`, or -1.
  int Dominant(const PixelBox& crop, bool faces) const;
  const std::vector<PartInView>& parts() const;
  const PartDetectorErrorModel& errors() const { return errors_; }
  const SyntheticHandDetectorErrors& detector_errors() const { return detector_; }
  /// A noise stream for one call on `crop`.
  SyntheticRng RngFor(const PixelBox& crop, uint64_t salt) const;

 private:
  PartDetectorErrorModel errors_;
  SyntheticHandDetectorErrors detector_;
  uint64_t seed_;
  int frame_ = 0, view_ = 0;
  const std::vector<PartInView>* parts_ = nullptr;
};

/// The hand detector (see the file comment).
class SyntheticHandDetector : public HandDetector {
 public:
  explicit SyntheticHandDetector(const SyntheticPartScene& scene) : scene_(scene) {}
  std::vector<DetectedBox> Detect(const ViewFrame& frame, const PixelBox& roi) override;

 private:
  const SyntheticPartScene& scene_;
};

/// The 21-keypoint detector (see the file comment).
class SyntheticHandKeypoints : public HandKeypointDetector {
 public:
  explicit SyntheticHandKeypoints(const SyntheticPartScene& scene) : scene_(scene) {}
  Eigen::Matrix3Xd Detect(const ViewFrame& frame, const PixelBox& crop) override;

 private:
  const SyntheticPartScene& scene_;
};

/// The hand pose regressor (see the file comment).
class SyntheticHandRegressor : public HandPoseRegressor {
 public:
  explicit SyntheticHandRegressor(const SyntheticPartScene& scene) : scene_(scene) {}
  HandRegression Regress(const ViewFrame& frame, const PixelBox& crop, BodyPart side) override;

 private:
  const SyntheticPartScene& scene_;
};

/// The face landmark detector (see the file comment).
class SyntheticFaceLandmarks : public FaceLandmarkDetector {
 public:
  explicit SyntheticFaceLandmarks(const SyntheticPartScene& scene) : scene_(scene) {}
  std::optional<FaceDetection> Detect(const ViewFrame& frame, const PixelBox& roi) override;

 private:
  const SyntheticPartScene& scene_;
};

/// The four synthetic backends over one scene.
struct SyntheticPartBackends {
  SyntheticPartBackends(PartDetectorErrorModel errors = {}, SyntheticHandDetectorErrors detector = {}, uint64_t seed = 1)
      : scene(errors, detector, seed), hands(scene), keypoints(scene), regressor(scene), faces(scene) {}
  SyntheticPartBackends(const SyntheticPartBackends&) = delete;
  SyntheticPartBackends& operator=(const SyntheticPartBackends&) = delete;
  PartBackends Backends() { return {&hands, &keypoints, &regressor, &faces}; }

  SyntheticPartScene scene;
  SyntheticHandDetector hands;
  SyntheticHandKeypoints keypoints;
  SyntheticHandRegressor regressor;
  SyntheticFaceLandmarks faces;
};

}  // namespace tcap
