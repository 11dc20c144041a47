#include "calibration/check/check_sequence.h"

#include <stdexcept>

#include "fusion/association/four_d_associator.h"

namespace tcap {

bool SequenceCheck::AnyMoved() const {
  for (const CameraCheck& c : cameras)
    if (c.moved) return true;
  return false;
}

SequenceCheck CheckSequence(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                            const std::vector<std::int64_t>& frame_ids, const std::vector<FrameDetections>& frames,
                            const CalibrationCheckOptions& options, const AssociationOptions& association) {
  if (frame_ids.size() != frames.size())
    throw std::invalid_argument("CheckSequence: " + std::to_string(frame_ids.size()) + " frame ids for " +
                                std::to_string(frames.size()) + " frames");
  CalibrationChecker checker(cameras, options);
  FourDAssociator associator(cameras, layout, association);
  SequenceCheck result;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Skeleton3D> people = associator.Process(frames[i]);
    if (auto window = checker.AddFrame(frame_ids[i], frames[i], people)) result.windows.push_back(std::move(*window));
    ++result.frames;
  }
  if (auto window = checker.Finish()) result.windows.push_back(std::move(*window));
  result.cameras = checker.cameras();
  return result;
}

}  // namespace tcap
