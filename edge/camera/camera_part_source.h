#pragma once
/// @file The hand and face backends of a camera edge (Zhang et al., ICCV 2021, Section 4.2)
/// on the frames its CameraDetectionSource read: the palm detector inside RoI_alpha, the
/// hand landmark network for the 21 keypoints and, through the pose fit, the regression
/// modality of the double-check NMS, and dlib's 68 face landmarks. What the synthetic
/// world's part source is for synthetic edges (part_source.h), for real cameras.

#include <memory>
#include <optional>

#include "edge/camera/camera_detection_source.h"
#include "edge/detectors/dlib_face_detector.h"
#include "edge/detectors/hand_backends.h"
#include "edge/node/part_source.h"

namespace tcap {

/// What tracking saved so far (hand_tracking.h, DlibFaceOptions::track).
struct CameraPartTracking {
  int hand_rois_tracked = 0;   ///< hand RoIs answered from the last frame's hands
  int hand_rois_searched = 0;  ///< hand RoIs the palm detector (or the RoI itself) searched
  int hand_rois_skipped = 0;   ///< hand RoIs whose search was not due
  int faces_tracked = 0;       ///< faces placed from the last frame's landmarks
  int face_hog_runs = 0;       ///< head RoIs HOG searched
};

/// Which networks a camera edge's part bootstrapping runs.
struct CameraPartOptions {
  HandBackendOptions hand;  ///< model_dir is required
  DlibFaceOptions face;
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// A PartSource over a camera's frames. The keypoint detector and the pose regressor share
/// one hand network (one set of forward passes per hand box); they differ in what they make
/// of it (2D landmarks; a fit of the world landmarks to the body model's hand).
class CameraPartSource : public PartSource {
 public:
  /// `frames` (which reads and keeps the images) must outlive this source.
  /// @throws std::invalid_argument for invalid options; std::runtime_error for a missing
  /// model, naming it and the fix.
  CameraPartSource(const CameraDetectionSource& frames, int camera_index, CameraPartOptions options);
  ~CameraPartSource() override;

  /// The backends on frame `frame`'s image, or nothing when that frame was not read (or
  /// is no longer kept: CameraDetectionSource::kKeptImages).
  std::optional<PartBackends> Prepare(int frame, ViewFrame* view) override;

  /// Counts since construction.
  CameraPartTracking tracking() const;

 private:
  struct Networks;
  const CameraDetectionSource* frames_;
  int camera_index_;
  std::unique_ptr<Networks> networks_;
};

}  // namespace tcap
