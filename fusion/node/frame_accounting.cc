#include "fusion/node/frame_accounting.h"

#include <algorithm>

namespace tcap {

FrameAccounting::FrameAccounting(int64_t expected_frames) : expected_frames_(expected_frames) {}

void FrameAccounting::Assembled(int64_t frame_id) {
  // Before the first frame: with a known frame count the run starts at 0.
  const int64_t previous = any_ ? last_ : (expected_frames_ > 0 ? -1 : frame_id - 1);
  if (frame_id > previous + 1) frames_lost_ += frame_id - previous - 1;
  last_ = std::max(last_, frame_id);
  any_ = true;
}

void FrameAccounting::Finish() {
  if (expected_frames_ <= 0) return;
  const int64_t end = expected_frames_ - 1;
  if (end > last_) frames_lost_ += end - last_;
  last_ = std::max(last_, end);
}

void AddFrameAccounting(const FrameAccounting& accounting, const std::vector<Camera>& cameras,
                        const std::vector<CameraDelivery>& deliveries, dds::HealthReport* report) {
  report->frames_lost = static_cast<uint64_t>(accounting.frames_lost());
  for (size_t c = 0; c < cameras.size() && c < deliveries.size(); ++c)
    report->counters.push_back({"lost_" + cameras[c].name(), static_cast<uint64_t>(accounting.CameraLost(deliveries[c]))});
}

}  // namespace tcap
