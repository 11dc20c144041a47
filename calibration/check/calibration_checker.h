#pragma once
/// @file The calibration check, frame by frame: per camera and window of frames, robust
/// statistics of its leave-one-out residuals (leave_one_out.h), a baseline per camera, and
/// a verdict when a camera's residual shift jumps against its baseline by more than the
/// other cameras' do (CalibrationCheckOptions). The same object runs offline
/// (`tcap calibration check`) and live in the fusion node.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "calibration/check/check_options.h"
#include "calibration/check/shift_onset.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Robust summary of one camera's residuals over one window.
struct ResidualStats {
  double median_px = 0.0;  ///< median residual length; NaN when count is 0
  double p90_px = 0.0;     ///< 90th percentile of the lengths; NaN when count is 0
  std::size_t count = 0;   ///< residuals measured
  /// Their systematic part: the per-axis median of the residual vectors (detection minus
  /// projection), and its length (NaN when count is 0).
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double shift_px = 0.0;
};

/// One window of frames, closed: every camera's residuals and verdict in it.
struct CheckWindow {
  std::int64_t first_frame = 0;  ///< the window covers frame ids [first_frame, last_frame]
  std::int64_t last_frame = 0;
  int frames = 0;                      ///< frames fed in it
  std::vector<ResidualStats> cameras;  ///< rig order
  /// Judged: the camera had at least min_samples residuals. Suspect: judged, its shift
  /// passed the tests of CalibrationCheckOptions (min_shift_px, rig_ratio) against the
  /// judged cameras not flagged as moved, and, unless it is flagged itself, it stands out
  /// most of the cameras not flagged (one new suspect per window).
  std::vector<bool> judged, suspect;
};

/// Where one camera stands.
struct CameraCheck {
  std::string camera;    ///< its name
  ResidualStats latest;  ///< of the newest closed window
  /// Median shift of its first baseline_windows judged windows in which it was not
  /// suspect (pixels); NaN until it has them.
  double baseline_px = 0.0;
  /// Consecutive suspect windows up to the newest one it was judged in.
  int suspect_windows = 0;
  /// Flagged: suspect for persist_windows judged windows in a row. It stays flagged.
  bool moved = false;
  /// With moved: the frame its shift changed at (ShiftOnset over the window before the
  /// suspect run and the run's first window; the run's first frame when nothing came
  /// before it); -1 otherwise.
  std::int64_t moved_at_frame = -1;
  /// With moved: its shift before (its baseline; with against_rig, the other cameras'
  /// median shift in the first suspect window) and in the window that flagged it, the
  /// persist_windows-th suspect one (pixels).
  double before_px = 0.0, after_px = 0.0;
  /// With moved: it had no baseline yet, so it was off from its first judged windows on.
  bool against_rig = false;
};

/// "camera C moved at about frame N: residual shift A px -> B px", or for a camera off
/// from its first frames (against_rig) "... residual shift B px where the other cameras show
/// A px (off from its first frames)": the line the CLI and the fusion node print for a
/// flagged camera (nothing after it, no newline).
std::string DescribeMove(const CameraCheck& camera);

/// Incremental calibration check of one rig. Feed the frames in increasing frame id; a
/// window spans window_frames frame ids from the first frame fed, and closes when a frame
/// past it arrives (or at Finish). Not thread-safe.
class CalibrationChecker {
 public:
  /// @throws std::invalid_argument for invalid options or fewer than 3 cameras (leaving one
  /// out must leave two).
  explicit CalibrationChecker(std::vector<Camera> cameras, CalibrationCheckOptions options = {});

  /// Measures one frame (LeaveOneOutResiduals of `views`, one per camera, against the
  /// frame's fused `people`; cameras flagged as moved help triangulate no other camera's
  /// points) and adds it; returns the window the frame closed, if any.
  /// @throws std::invalid_argument as LeaveOneOutResiduals, and for a frame id below the
  /// last one fed.
  std::optional<CheckWindow> AddFrame(std::int64_t frame_id, const FrameDetections& views,
                                      const std::vector<Skeleton3D>& people);
  /// Adds one frame's residuals measured already (one list per camera, pixels).
  /// @throws std::invalid_argument for a list count other than the camera count, or a frame
  /// id below the last one fed.
  std::optional<CheckWindow> AddResiduals(std::int64_t frame_id,
                                          const std::vector<std::vector<Eigen::Vector2d>>& residuals);
  /// Closes the open window, if it holds frames (the end of a run).
  std::optional<CheckWindow> Finish();

  /// Every camera's state after the windows closed so far, rig order.
  const std::vector<CameraCheck>& cameras() const { return state_; }
  const CalibrationCheckOptions& options() const { return options_; }

 private:
  /// What a camera's verdicts need beyond CameraCheck.
  struct Progress {
    std::vector<double> baseline_shifts;   ///< shifts of its first judged, unsuspect windows
    std::vector<Eigen::Vector2d> open;     ///< residuals of the open window
    /// Per-frame shifts (frames with residuals) of the open window and the persist_windows
    /// windows before it.
    std::deque<FrameShift> recent;
    std::int64_t run_frame = -1;                      ///< first frame of its current suspect run
    double run_before_px = 0.0;    ///< CameraCheck::before_px of that run
    bool run_against_rig = false;  ///< CameraCheck::against_rig of that run
  };
  CheckWindow Close();
  /// Sets the window's verdicts and moves every camera's state on.
  void Judge(CheckWindow* window);
  /// The shift of camera `c` in `stats` relative to its baseline (or baseline_min_px).
  double RelativeShift(std::size_t c, const ResidualStats& stats) const;
  void Advance(std::size_t camera, const CheckWindow& window, double others_shift);
  void Flag(std::size_t camera);

  std::vector<Camera> cameras_;
  CalibrationCheckOptions options_;
  std::vector<CameraCheck> state_;
  std::vector<Progress> progress_;
  std::optional<std::int64_t> origin_;  ///< first frame id fed
  std::int64_t open_index_ = 0;         ///< window index of the open window, from origin_
  std::int64_t last_frame_ = 0;
  int open_frames_ = 0;
};

}  // namespace tcap
