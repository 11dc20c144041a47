#include "orchestration/recorded_sequence.h"

#include "common/io/calibration_io.h"
#include "common/io/detection_io.h"

namespace tcap {

std::optional<RecordedSequence> LoadRecordedSequence(const std::string& calibration, const std::string& detections,
                                                     const std::string& command, std::ostream& err) {
  try {
    RecordedSequence sequence;
    sequence.cameras = LoadCalibration(calibration);
    sequence.frames = LoadDetectionSequence(detections, sequence.cameras);
    return sequence;
  } catch (const std::exception& e) {
    err << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace tcap
