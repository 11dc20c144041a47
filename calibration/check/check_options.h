#pragma once
/// @file Every threshold of the calibration check (CalibrationChecker), in one place.

namespace tcap {

/// Options of the calibration check: how the per-camera residuals are measured
/// (LeaveOneOutResiduals) and when a camera counts as moved (CalibrationChecker).
struct CalibrationCheckOptions {
  // --- Residuals: which keypoints count and how they are matched across views.
  /// Detector score a matched keypoint needs to take part: weak keypoints are often the
  /// wrong joint, and their errors would say nothing about the calibration.
  double min_score = 0.5;
  /// Views that must see a person's keypoint confidently for it to be measured (>= 3):
  /// leaving one out must leave two to triangulate from.
  int min_views = 3;
  /// A view's keypoint is matched to the fused person's projected joint within this
  /// fraction of the person's projected size (box diagonal), at least gate_min_px. Wider
  /// than the quality report's 0.1: a camera that moved sees its people shifted by tens of
  /// pixels, and those are the keypoints the check must still find.
  double gate_fraction = 0.25;
  double gate_min_px = 20.0;
  /// The point is triangulated from the other views robustly: views off by more than this
  /// (pixels) are left out of the point, so a second bad camera does not spread its error.
  double support_outlier_px = 15.0;

  // --- Windows and verdicts. A camera is judged by the shift of its residuals (the
  // per-axis median of the residual vectors, ResidualStats::shift_px): detector noise
  // points every way and cancels out, while a camera that turned or moved sees every
  // detection displaced about the same way. On Shelf the shift of a right camera stays
  // below 4.5 px where its residual median is 6-12 px, and a 1 deg turn adds about 20 px.
  /// Residuals are summarised per camera over windows of this many frame ids (2 s at 25 Hz).
  int window_frames = 50;
  /// Residuals a camera needs in a window to be judged in it (fewer: nobody was seen well).
  int min_samples = 100;
  /// The camera's baseline is the median shift of its first this many judged windows in
  /// which it was not suspect.
  int baseline_windows = 3;
  /// A baseline never counts as smaller than this (pixels): against a near-zero baseline any
  /// noise would be a jump.
  double baseline_min_px = 3.0;
  /// A window shift below this (pixels) is never a moved camera, however it compares.
  double min_shift_px = 6.0;
  /// A camera is suspect in a window when its shift, relative to its baseline (or to
  /// baseline_min_px before it has one), is at least this many times the median of the other
  /// cameras' relative shifts: it jumped against its own past by more than the rig did.
  /// Comparing with the rig keeps a camera whose residuals grew only because the moved one
  /// helped triangulate its points from being flagged with it.
  double rig_ratio = 2.0;
  /// Consecutive suspect windows before a camera is flagged as moved.
  int persist_windows = 2;

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

}  // namespace tcap
