#pragma once
/// @file Which frames of a run the fusion node lost, and for which cameras: frame ids it
/// never assembled (no view of them arrived: the edges skipped them, or fusion stopped
/// first) and, per camera, the frames without that camera's view.

#include <cstdint>
#include <vector>

#include "common/dds/convert.h"
#include "common/geometry/camera.h"
#include "fusion/assembly/frame_assembler.h"

namespace tcap {

/// Counts the frame ids a fusion run never assembled. The run's frames are 0 ..
/// expected_frames - 1 when the rig's frame count is known (a frame id the edges never
/// sent is lost however early), else the first to the last frame assembled. The frames
/// assembled without a camera's view are the assembler's (CameraDelivery::missing).
class FrameAccounting {
 public:
  /// `expected_frames` <= 0: unknown.
  explicit FrameAccounting(int64_t expected_frames);

  /// Frame `frame_id` was assembled. Frame ids come in increasing order; the ids skipped
  /// since the previous one are lost.
  void Assembled(int64_t frame_id);
  /// The frame ids of the run after the last assembled one are lost too (once, at the end).
  void Finish();

  /// Frame ids of the run never assembled.
  int64_t frames_lost() const { return frames_lost_; }
  /// Frames of the run without the view of the camera delivering `delivery`: assembled
  /// without it, or never assembled at all.
  int64_t CameraLost(const CameraDelivery& delivery) const { return delivery.missing + frames_lost_; }

 private:
  int64_t expected_frames_;
  int64_t last_ = -1;  ///< last frame id assembled (-1: none yet)
  bool any_ = false;
  int64_t frames_lost_ = 0;
};

/// Adds `accounting` to a fusion health report: frames_lost, and per camera (`deliveries`
/// in camera order) a counter "lost_<camera name>" (CameraLost; exported per camera as
/// outcome "lost").
void AddFrameAccounting(const FrameAccounting& accounting, const std::vector<Camera>& cameras,
                        const std::vector<CameraDelivery>& deliveries, dds::HealthReport* report);

}  // namespace tcap
