#pragma once
/// @file Frame assembly in the fusion node: per-camera samples in, whole frames out, with a
/// deadline so that a slow or dead camera never blocks the rig.

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "common/skeleton/detections.h"
#include "fusion/assembly/frame_id_guard.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// Options of FrameAssembler.
struct FrameAssemblerOptions {
  /// Cameras in the rig (indices 0..camera_count-1).
  int camera_count = 0;
  /// How long a frame waits for its missing views after its first view arrived (ms).
  double deadline_ms = 40.0;
  /// Consecutive frames a camera may miss before it leaves the expected set (it rejoins
  /// with its next sample). Until then frames wait for it up to the deadline.
  int drop_after_missed = 10;
  /// Frames waiting at once; beyond this the oldest is completed at once (bounded memory
  /// and latency even when the clock stalls).
  int max_pending_frames = 8;
  /// Recorded sources (video files, image folders) under flow control: no frame is
  /// completed for lateness. A frame waits for every expected camera however slow its
  /// detection is; deadline_ms is not used. A camera that sent nothing at all for stall_ms
  /// while a frame waits for it (a dead or hung edge) leaves the expected set, and rejoins
  /// with its next sample, as in live mode.
  bool complete_frames = false;
  /// complete_frames: how long a silent camera is waited for (ms).
  double stall_ms = 30000.0;
  /// Which frame ids are plausible: a sample far from the rig's current frame is refused
  /// (SampleVerdict::kOutOfWindow) unless most cameras agree the clock jumped.
  FrameIdGuardOptions frame_ids;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// What happened to a sample given to FrameAssembler::Add.
enum class SampleVerdict {
  kAccepted,
  kLate,          ///< its frame was already assembled: too late to use
  kDuplicate,     ///< the camera already delivered this frame
  kBadCamera,     ///< camera index outside the rig
  kMalformed,     ///< detections not shaped for the layout
  kOutOfWindow,   ///< frame id far from the rig's current frame (corrupt, forged, or a lone camera's jump)
};

/// One assembled frame: every camera's detections (empty where it did not deliver).
struct AssembledFrame {
  int64_t frame_id = 0;
  FrameDetections views;
  std::vector<bool> present;  ///< per camera: its sample arrived in time
  bool complete = false;      ///< every expected camera delivered
};

/// Per-camera delivery counters.
struct CameraDelivery {
  int64_t received = 0;   ///< samples used in a frame
  int64_t late = 0;       ///< samples that came after their frame was assembled
  int64_t missing = 0;    ///< frames assembled without this camera
  int64_t rejected = 0;   ///< duplicates, malformed samples
  /// Samples refused for a frame id far from the rig's (and waiting frames of its that
  /// were discarded for that reason once the rig's frame was known).
  int64_t out_of_window = 0;
  int consecutive_missed = 0;
  bool expected = true;   ///< part of the set frames wait for
  int64_t stalls = 0;     ///< complete_frames: times it left the expected set for silence
};

/// Collects the per-camera samples of each frame and hands out frames in frame-id order:
/// a frame is ready when every expected camera delivered, or (live) when its deadline
/// (first arrival + deadline_ms) passed, or (complete_frames) when the cameras it waits
/// for stalled, or when too many frames wait. Cameras that keep missing
/// frames are dropped from the expected set and re-admitted when they deliver again.
/// Time is passed in explicitly, so the class runs the same live, in replay and in tests.
class FrameAssembler {
 public:
  using Clock = std::chrono::steady_clock;

  /// @throws std::invalid_argument on invalid options or layout.
  FrameAssembler(const FrameAssemblerOptions& options, const SkeletonLayout& layout);

  /// Offers camera `camera`'s detections of frame `frame_id`, received at `now`.
  SampleVerdict Add(int camera, int64_t frame_id, ViewDetections detections, Clock::time_point now);
  /// Frames ready at `now`, oldest first.
  std::vector<AssembledFrame> Poll(Clock::time_point now);
  /// Assembles every waiting frame now (end of stream).
  std::vector<AssembledFrame> Flush();
  /// The earliest deadline among waiting frames, to bound a wait.
  std::optional<Clock::time_point> NextDeadline() const;

  const std::vector<CameraDelivery>& delivery() const { return delivery_; }
  int pending_frames() const { return static_cast<int>(pending_.size()); }
  /// Frame id of the last assembled frame (-1 before the first).
  int64_t last_assembled() const { return last_assembled_; }
  /// Whether a frame id is near the rig's current frame (FrameIdGuard::Near): what other
  /// per-frame samples (part observations) are held to.
  bool InWindow(int64_t frame_id) const { return guard_.Near(frame_id, last_assembled_); }
  /// Times most cameras agreed that the rig's clock jumped and assembly followed them.
  int64_t clock_jumps() const { return clock_jumps_; }

 private:
  struct Pending {
    int64_t frame_id;
    Clock::time_point deadline;  ///< live mode
    Clock::time_point created;   ///< first sample's arrival
    std::vector<std::optional<ViewDetections>> views;
  };
  bool Complete(const Pending& p) const;
  /// complete_frames: when camera `c` counts as stalled for frame `p`.
  Clock::time_point StallTime(const Pending& p, int c) const;
  /// complete_frames: drops the cameras `p` waits for that stalled by `now`.
  void DropStalled(const Pending& p, Clock::time_point now);
  AssembledFrame Assemble(Pending&& p);
  /// Follows the rig's clock to `frame_id`: what waits is assembled as it is (handed out by
  /// the next Poll), and frames from frame_id on are taken.
  void JumpTo(int64_t frame_id);
  /// Discards the oldest waiting frame when it lies beyond the window of the last assembled
  /// one (its samples came before the rig's frame was known); returns whether it did.
  bool DiscardImplausibleOldest();

  FrameAssemblerOptions options_;
  const SkeletonLayout* layout_;
  std::deque<Pending> pending_;  ///< ascending frame id
  std::vector<CameraDelivery> delivery_;
  std::vector<std::optional<Clock::time_point>> last_heard_;  ///< per camera: its latest sample
  int64_t last_assembled_ = -1;
  FrameIdGuard guard_;
  std::vector<AssembledFrame> jumped_;  ///< assembled by JumpTo, handed out by Poll
  int64_t clock_jumps_ = 0;
};

}  // namespace tcap
