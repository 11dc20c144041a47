#pragma once
/// @file A recorded sequence as the offline commands read it: the rig and every frame.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// The rig's calibration and all frames of recorded detections, in rig order.
struct RecordedSequence {
  std::vector<Camera> cameras;
  std::vector<FrameDetections> frames;
};

/// Loads a calibration file and a detection folder (common/io). On failure prints
/// "<command>: <what went wrong>" to `err` and returns nothing.
std::optional<RecordedSequence> LoadRecordedSequence(const std::string& calibration, const std::string& detections,
                                                     const std::string& command, std::ostream& err);

}  // namespace tcap
