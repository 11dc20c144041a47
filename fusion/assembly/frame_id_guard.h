#pragma once
/// @file Plausibility of the frame ids samples claim: a corrupt or forged id (far ahead of
/// the rig, or far behind it) must neither stop fusion nor make it skip the real frames,
/// while a rig whose clock really moved (fusion stalled, every edge restarted) is followed.

#include <cstdint>
#include <optional>
#include <vector>

namespace tcap {

/// Options of FrameIdGuard.
struct FrameIdGuardOptions {
  /// A sample more than this many frames ahead of, or behind, the rig's current frame is
  /// outside the window (10 s at 30 Hz; far above the skew of a rig's edges, which are a
  /// frame apart paced and a deadline apart live).
  int64_t max_frames_away = 300;
  /// Consecutive outside samples each camera of a majority (more than half of the rig)
  /// must send before the window moves to them: a real jump of the rig's clock. One camera
  /// (a forged or broken sender) never moves it.
  int jump_after = 3;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// Decides whether a camera's frame id is near the rig's current frame, and when the rig's
/// cameras agree that the clock jumped. Data in, verdict out: the caller keeps the frames.
class FrameIdGuard {
 public:
  /// @throws std::invalid_argument when camera_count < 1 or the options are invalid.
  FrameIdGuard(int camera_count, const FrameIdGuardOptions& options);

  /// True when `frame_id` lies within max_frames_away of `current` (the last assembled
  /// frame; -1 before the first, when every id is inside). An outside id extends the
  /// camera's streak of outside samples; an inside one ends it. `camera` must be valid.
  bool Inside(int camera, int64_t frame_id, int64_t current);
  /// True when `frame_id` lies within the window of `current`, without recording anything.
  bool Near(int64_t frame_id, int64_t current) const;
  /// After an outside sample: when more than half of the cameras sent jump_after outside
  /// samples in a row each, the frame the rig jumped to (the lowest of their latest ids)
  /// and every streak restarts; otherwise nothing.
  std::optional<int64_t> Jump();

  const FrameIdGuardOptions& options() const { return options_; }

 private:
  FrameIdGuardOptions options_;
  std::vector<int> streak_;        ///< per camera: consecutive outside samples
  std::vector<int64_t> latest_;    ///< per camera: its latest outside frame id
};

}  // namespace tcap
