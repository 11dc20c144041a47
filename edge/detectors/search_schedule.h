#pragma once
/// @file When a RoI with nothing tracked in it is searched (the palm detector for hands,
/// HOG for faces): a detector that runs at a lower rate than the tracker. A RoI searched
/// without result (nothing tracked from it into the next frame) is searched again after
/// `interval` frames; it is followed from frame to frame by its overlap with the last one.

#include "edge/bootstrap/part_backends.h"
#include "edge/detectors/last_frame_memory.h"

namespace tcap {

/// Search rate of RoIs that hold no tracked part. Not thread safe.
class SearchSchedule {
 public:
  /// `interval` >= 1 (1: every frame); `overlap` in (0, 1), the IoU that makes two frames'
  /// RoIs the same one. @throws std::invalid_argument naming `who` for others.
  SearchSchedule(int interval, double overlap, const char* who);

  /// Whether `roi` (of a frame where nothing tracked lies in it) is due for a search. When
  /// it is, call Searched() after the search; when not, the skip is recorded.
  bool Due(const ViewFrame& frame, const PixelBox& roi);
  /// Records that `roi` was searched in `frame`.
  void Searched(const ViewFrame& frame, const PixelBox& roi) { memory_.Record(frame, {roi, 0}); }

 private:
  struct Entry {
    PixelBox roi;
    int frames_since_search = 0;
  };
  int interval_;
  double overlap_;
  LastFrameMemory<Entry> memory_;
};

}  // namespace tcap
