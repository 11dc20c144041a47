#pragma once
/// @file Where an edge node's per-frame body detections come from: a camera's frames run
/// through a body backend (camera_detection_source.h), or detections computed beforehand
/// (recordings, the synthetic world: RecordedDetections). The node asks frame by frame, in
/// increasing order, so a live camera is never read ahead of time.

#include <optional>
#include <string>
#include <vector>

#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// Frames a source could not give detections for, by reason.
struct DetectionSkips {
  int failed = 0;      ///< the frame could not be read or decoded
  int wrong_size = 0;  ///< the frame is not the size of the camera's calibration
};

/// A per-frame provider of one camera's body detections.
class DetectionSource {
 public:
  virtual ~DetectionSource() = default;
  /// The detections of frame `frame` (>= 0) in layout(), or nothing when the source has no
  /// usable data for it (counted in skips()); the caller goes on with the next frame.
  virtual std::optional<ViewDetections> Detect(int frame) = 0;
  /// How many frames the source holds; nothing for a live camera (run until stopped).
  virtual std::optional<int> FrameCount() const = 0;
  /// The joint layout of the detections (sent with them: DetectionsMessage::layout).
  virtual const SkeletonLayout& layout() const = 0;
  /// The frames Detect() had nothing for so far.
  virtual DetectionSkips skips() const { return {}; }
};

/// Detections computed beforehand, one entry per frame.
class RecordedDetections : public DetectionSource {
 public:
  /// `layout` must outlive the source (the layouts of layout.h are static).
  explicit RecordedDetections(std::vector<ViewDetections> frames, const SkeletonLayout& layout = Body25Layout())
      : frames_(std::move(frames)), layout_(&layout) {}

  std::optional<ViewDetections> Detect(int frame) override {
    if (frame < 0 || frame >= static_cast<int>(frames_.size())) return std::nullopt;
    return frames_[static_cast<size_t>(frame)];
  }
  std::optional<int> FrameCount() const override { return static_cast<int>(frames_.size()); }
  const SkeletonLayout& layout() const override { return *layout_; }

 private:
  std::vector<ViewDetections> frames_;
  const SkeletonLayout* layout_;
};

}  // namespace tcap
