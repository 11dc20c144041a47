#pragma once
/// @file The calibration check of a whole recorded sequence (`tcap calibration check`):
/// the people of every frame fused on the rig under test, then CalibrationChecker.

#include <cstdint>
#include <vector>

#include "calibration/check/calibration_checker.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "fusion/association/association_options.h"

namespace tcap {

/// What CheckSequence found.
struct SequenceCheck {
  std::vector<CheckWindow> windows;  ///< every closed window, in order
  std::vector<CameraCheck> cameras;  ///< every camera's state at the end, rig order
  std::int64_t frames = 0;           ///< frames checked
  /// Whether any camera is flagged as moved.
  bool AnyMoved() const;
};

/// Checks `cameras` against the detections of `frames` (one per camera each, `layout`;
/// frame_ids[i] is the id of frames[i], increasing). Each frame's people come from 4D
/// association and tracking (FourDAssociator) on the rig under test, as the fusion node
/// fuses them live: recorded skeletons, if any, were fused on the rig of the run, which
/// need not be the calibration checked now.
/// @throws std::invalid_argument for invalid options, fewer than 3 cameras, frame_ids and
/// frames of different lengths, or detections that do not fit the rig or layout.
SequenceCheck CheckSequence(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                            const std::vector<std::int64_t>& frame_ids, const std::vector<FrameDetections>& frames,
                            const CalibrationCheckOptions& options = {}, const AssociationOptions& association = {});

}  // namespace tcap
