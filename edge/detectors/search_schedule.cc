#include "edge/detectors/search_schedule.h"

#include <stdexcept>
#include <string>

namespace tcap {

SearchSchedule::SearchSchedule(int interval, double overlap, const char* who) : interval_(interval), overlap_(overlap) {
  if (interval < 1) throw std::invalid_argument(std::string(who) + ": the search interval must be >= 1 frame");
  if (!(overlap > 0 && overlap < 1)) throw std::invalid_argument(std::string(who) + ": the RoI overlap must be in (0, 1)");
}

bool SearchSchedule::Due(const ViewFrame& frame, const PixelBox& roi) {
  for (const Entry& e : memory_.Previous(frame)) {
    if (IntersectionOverUnion(e.roi, roi) <= overlap_) continue;
    if (e.frames_since_search + 1 >= interval_) return true;
    memory_.Record(frame, {roi, e.frames_since_search + 1});
    return false;
  }
  return true;
}

}  // namespace tcap
