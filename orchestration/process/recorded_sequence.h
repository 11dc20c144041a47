#pragma once
/// @file A recorded sequence as the offline commands read it: the rig and every frame.

#include <cstdint>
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
  std::vector<int64_t> frame_ids;  ///< frame_ids[i] numbers frames[i] (0, 1, ... for folders)
};

/// Loads a calibration file and a detection folder (common/io). On failure prints
/// "<command>: <what went wrong>" to `err` and returns nothing.
std::optional<RecordedSequence> LoadRecordedSequence(const std::string& calibration, const std::string& detections,
                                                     const std::string& command, std::ostream& err);

/// Checks that `cameras`, read from the calibration file `calibration`, are the cameras of
/// the recording `recording` whose rig is `recorded`: the same count, names and order, as
/// a calibration given for a recording must be (another calibration of the same rig).
/// @throws std::invalid_argument naming both files and the first camera that differs.
void CheckRecordingCameras(const std::string& recording, const std::vector<Camera>& recorded,
                           const std::string& calibration, const std::vector<Camera>& cameras);

/// Loads a tcap recording (common/recording: rig and detections of a live run); warnings
/// about a truncated file go to `err`. BODY_25 recordings only.
std::optional<RecordedSequence> LoadRecording(const std::string& path, const std::string& command, std::ostream& err);

}  // namespace tcap
