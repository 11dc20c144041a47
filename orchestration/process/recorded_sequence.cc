#include "orchestration/process/recorded_sequence.h"

#include <fmt/format.h>

#include <stdexcept>

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"
#include "common/recording/recording_reader.h"
#include "orchestration/nodes/option_checks.h"

namespace tcap {

std::optional<RecordedSequence> LoadRecordedSequence(const std::string& calibration, const std::string& detections,
                                                     const std::string& command, std::ostream& err) {
  try {
    RecordedSequence sequence;
    sequence.cameras = LoadCalibration(calibration);
    RequireTwoCameras(calibration, sequence.cameras.size());
    sequence.frames = LoadDetectionSequence(detections, sequence.cameras);
    for (size_t f = 0; f < sequence.frames.size(); ++f) sequence.frame_ids.push_back(static_cast<int64_t>(f));
    return sequence;
  } catch (const std::exception& e) {
    err << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

void CheckRecordingCameras(const std::string& recording, const std::vector<Camera>& recorded,
                           const std::string& calibration, const std::vector<Camera>& cameras) {
  if (recorded.size() != cameras.size())
    throw std::invalid_argument(
        fmt::format("{} holds {} cameras, {} has {}", recording, recorded.size(), calibration, cameras.size()));
  for (size_t c = 0; c < cameras.size(); ++c)
    if (recorded[c].name() != cameras[c].name())
      throw std::invalid_argument(fmt::format("{}: camera {} is \"{}\" but {} names it \"{}\"", recording, c,
                                              recorded[c].name(), calibration, cameras[c].name()));
}

std::optional<RecordedSequence> LoadRecording(const std::string& path, const std::string& command, std::ostream& err) {
  try {
    RecordingSequence recording = ReadRecordingSequence(path);
    for (const std::string& warning : recording.warnings) err << command << ": warning: " << warning << "\n";
    if (recording.layout.name != Body25Layout().name) {
      err << command << ": " << path << " holds " << recording.layout.name
          << " detections; the body pipeline replays BODY25 recordings\n";
      return std::nullopt;
    }
    RequireTwoCameras(path, recording.cameras.size());
    return RecordedSequence{std::move(recording.cameras), std::move(recording.frames), std::move(recording.frame_ids)};
  } catch (const std::exception& e) {
    err << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace tcap
