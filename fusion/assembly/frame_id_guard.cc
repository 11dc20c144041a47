#include "fusion/assembly/frame_id_guard.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace tcap {

void FrameIdGuardOptions::Validate() const {
  if (max_frames_away < 1) throw std::invalid_argument("FrameIdGuardOptions: max_frames_away must be >= 1");
  if (jump_after < 1) throw std::invalid_argument("FrameIdGuardOptions: jump_after must be >= 1");
}

FrameIdGuard::FrameIdGuard(int camera_count, const FrameIdGuardOptions& options)
    : options_(options), streak_(std::max(camera_count, 0), 0), latest_(std::max(camera_count, 0), 0) {
  if (camera_count < 1) throw std::invalid_argument("FrameIdGuard: camera_count must be >= 1");
  options_.Validate();
}

bool FrameIdGuard::Near(int64_t frame_id, int64_t current) const {
  if (current < 0) return true;
  // Ids are bounded on the wire (kMaxFrameId), so the differences cannot overflow.
  return frame_id <= current + options_.max_frames_away && frame_id >= current - options_.max_frames_away;
}

bool FrameIdGuard::Inside(int camera, int64_t frame_id, int64_t current) {
  if (Near(frame_id, current)) {
    streak_[camera] = 0;
    return true;
  }
  ++streak_[camera];
  latest_[camera] = frame_id;
  return false;
}

std::optional<int64_t> FrameIdGuard::Jump() {
  int agreeing = 0;
  int64_t lowest = std::numeric_limits<int64_t>::max();
  for (size_t c = 0; c < streak_.size(); ++c)
    if (streak_[c] >= options_.jump_after) {
      ++agreeing;
      lowest = std::min(lowest, latest_[c]);
    }
  if (2 * agreeing <= static_cast<int>(streak_.size())) return std::nullopt;
  std::fill(streak_.begin(), streak_.end(), 0);
  return lowest;
}

}  // namespace tcap
