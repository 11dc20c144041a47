#pragma once
/// @file What a backend found in the previous frame of each view, for tracking from frame
/// to frame as MediaPipe's hand tracker does (Bazarevsky et al., 2020: the last frame's
/// landmarks give the next crop, so the detector runs only where nothing is tracked).

#include <map>
#include <vector>

#include "edge/bootstrap/part_backends.h"

namespace tcap {

/// Items recorded per (view, frame), and read back one frame later. Only the frame right
/// before is remembered: after a skipped frame (a dropped or unreadable one) there is
/// nothing to track from, and the backend detects afresh. Not thread safe.
template <class Item>
class LastFrameMemory {
 public:
  /// What was recorded for frame `frame.frame - 1` of `frame.view`; empty when that frame
  /// was not seen.
  const std::vector<Item>& Previous(const ViewFrame& frame) const {
    static const std::vector<Item> kNone;
    const auto it = views_.find(frame.view);
    if (it == views_.end()) return kNone;
    const Slots& s = it->second;
    if (s.current.frame == frame.frame - 1) return s.current.items;
    if (s.current.frame == frame.frame && s.previous.frame == frame.frame - 1) return s.previous.items;
    return kNone;
  }

  /// Records `item` for `frame`. Frames of one view are expected in increasing order; a
  /// frame older than the last one recorded is ignored.
  void Record(const ViewFrame& frame, Item item) {
    Slots& s = views_[frame.view];
    if (frame.frame < s.current.frame) return;
    if (frame.frame != s.current.frame) {
      s.previous = std::move(s.current);
      s.current = {frame.frame, {}};
    }
    s.current.items.push_back(std::move(item));
  }

  /// Marks `frame` as seen with nothing found: the next frame then tracks nothing from the
  /// frame before it.
  void Touch(const ViewFrame& frame) {
    Slots& s = views_[frame.view];
    if (frame.frame <= s.current.frame) return;
    s.previous = std::move(s.current);
    s.current = {frame.frame, {}};
  }

 private:
  struct Slot {
    int frame = -2;  // no frame: never the one before a real frame (>= 0)
    std::vector<Item> items;
  };
  struct Slots {
    Slot current, previous;
  };
  std::map<int, Slots> views_;
};

}  // namespace tcap
