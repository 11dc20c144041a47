#pragma once
/// @file A camera's body detections from its frames: frame t of the camera's FrameSource
/// (video file, image sequence or device; frame index = rig time, frame_source.h) through the
/// MoveNet body backend, giving COCO-17 (or BODY_25) candidates in full-image pixels (DESIGN.md 1.1: the
/// edge runs the 2D body detector on every frame and sends only the detections).

#include <iosfwd>
#include <deque>
#include <memory>
#include <utility>

#include "common/geometry/camera.h"
#include "common/metrics/latency.h"
#include "edge/camera/detection_source.h"
#include "edge/capture/frame_fit.h"
#include "edge/capture/frame_source.h"
#include "edge/detectors/movenet_body_detector.h"

namespace tcap {

/// Runs a body detector over a camera's frames. Frames a few pixels off the calibrated size,
/// or at its aspect ratio, are mapped to it by the rule FitFramesToCalibration states (said
/// once on `log`). A frame that fails to decode, or whose size differs from the source's
/// (its intrinsics would not hold), is skipped with one line on `log` naming the frame and
/// the reason, and counted; later frames go on.
class CameraDetectionSource : public DetectionSource {
 public:
  /// `camera` is the calibration of the frames (its width and height are checked).
  /// @throws std::invalid_argument for a null source or detector; std::runtime_error when
  /// the source's image size cannot be fitted to the calibration's, naming both and the fix.
  CameraDetectionSource(std::unique_ptr<FrameSource> frames, std::unique_ptr<MoveNetBodyDetector> detector,
                        const Camera& camera, std::ostream& log);

  std::optional<ViewDetections> Detect(int frame) override;
  std::optional<int> FrameCount() const override { return frames_->FrameCount(); }
  /// The detector's MoveNetBodyOptions::layout.
  const SkeletonLayout& layout() const override { return *FindLayout(detector_->options().layout); }
  DetectionSkips skips() const override { return skips_; }

  /// The image of frame `frame` when it is among the last kKeptImages frames detected (the
  /// hand and face backends look at it after fusion's skeletons come back), else null.
  /// Valid until the next Detect call.
  const cv::Mat* Image(int frame) const;
  static constexpr int kKeptImages = 4;

  /// How the source's frames map to the calibration (the frames' size as the source first
  /// reported it; a live device's is the calibration's until known).
  const FrameFit& frame_fit() const { return fit_; }

  /// Per detected frame: the network's time (letterbox, forward pass, decoding), ms.
  LatencySummary detect_latency() const { return detect_ms_.Summary(); }

 private:
  std::unique_ptr<FrameSource> frames_;
  std::unique_ptr<MoveNetBodyDetector> detector_;
  FrameFit fit_;
  std::string name_;  ///< the camera's, for the log
  std::ostream* log_;
  DetectionSkips skips_;
  LatencyWindow detect_ms_{100000};
  std::deque<std::pair<int, cv::Mat>> recent_;  ///< the last kKeptImages detected frames
};

}  // namespace tcap
