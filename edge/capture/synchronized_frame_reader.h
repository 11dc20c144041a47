#pragma once
/// @file The frames of every camera of a rig, together by frame index: frame t of camera c
/// is the t-th frame of its source (recordings of synchronised cameras start on the same
/// instant). A camera without frame t gives an empty slot with the reason; the others go on.

#include <memory>
#include <optional>
#include <vector>

#include "edge/capture/frame_source.h"

namespace tcap {

/// How frames are checked against the calibration.
struct FrameReaderOptions {
  /// Per camera, the image size its calibration was made for (Camera::width/height, the
  /// calibration file's imgSize); empty: sizes are not checked; a 0 x 0 entry: that camera
  /// is not checked. A camera's intrinsics are only valid at that size.
  std::vector<cv::Size> expected_sizes;
  /// Frames of another size are scaled to the expected size instead of being an error: for
  /// videos recorded at another resolution of the same sensor area as the calibration.
  bool resize = false;
  int first_frame = 0;   ///< the index of the first frame read
  int max_frames = -1;   ///< stop after this many frames; -1: when every camera has ended

  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// What one camera gave so far.
struct CameraFrameStats {
  int delivered = 0;    ///< frames handed out (resized ones included)
  int failed = 0;       ///< frames that could not be read or decoded
  int wrong_size = 0;   ///< frames dropped for their size (resize off)
  int resized = 0;      ///< frames scaled to the expected size (resize on)
  int ended_at = -1;    ///< the first index past the camera's end, -1 while it runs
};

/// Frame t of every camera.
struct SynchronizedFrame {
  int index = 0;
  /// One per camera, in source order: kOk with the image, or empty with the status and reason.
  std::vector<FrameRead> views;
};

/// Reads N frame sources in step.
class SynchronizedFrameReader {
 public:
  /// @throws std::invalid_argument for no source, a null one or invalid options (an
  /// expected_sizes list of another length than the sources); std::runtime_error when a
  /// source's image size differs from its expected size and resize is off, naming the
  /// camera, the source, both sizes and the fix.
  SynchronizedFrameReader(std::vector<std::unique_ptr<FrameSource>> sources, FrameReaderOptions options = {});

  /// The next frame of every camera, or nothing once every camera has ended (or
  /// max_frames were read).
  std::optional<SynchronizedFrame> Next();

  int cameras() const { return static_cast<int>(sources_.size()); }
  const FrameSource& source(int camera) const { return *sources_.at(camera); }
  const std::vector<CameraFrameStats>& stats() const { return stats_; }

 private:
  FrameRead ReadView(int camera, int index);

  std::vector<std::unique_ptr<FrameSource>> sources_;
  FrameReaderOptions options_;
  std::vector<CameraFrameStats> stats_;
  int next_;
};

}  // namespace tcap
