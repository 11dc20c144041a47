#pragma once
/// @file How a camera's frames map onto the image its calibration was made for. Real rigs
/// hand over frames that are not quite the calibrated size: encoders pad or cut a few
/// pixels to whole 16-pixel blocks (a phone calibrated at 1088 x 1920 whose video is 1080 x
/// 1920), or a camera records at a lower resolution than it was calibrated at. Either is
/// accepted by a stated rule; anything else is refused with the fix, never dropped silently.

#include <opencv2/core.hpp>
#include <string>

namespace tcap {

/// The rule applied to a camera's frames.
enum class FrameSizeRule {
  kExact,  ///< the calibrated size
  /// At most FrameFitOptions::max_crop_px more or fewer columns and rows, missing or extra
  /// at the right and bottom: pixel coordinates are used as they are (the calibrated
  /// sensor's origin is the frame's).
  kCrop,
  /// The calibrated aspect ratio at another resolution: frames are resized to the
  /// calibrated size before detection, so detections are in calibrated pixels.
  kScale,
};

/// "exact", "crop" or "scale".
const char* FrameSizeRuleName(FrameSizeRule rule);

/// Options of FitFramesToCalibration.
struct FrameFitOptions {
  /// Largest difference per dimension taken as a crop (px); 16 is one encoder block.
  int max_crop_px = 16;
  /// Largest relative difference of the aspect ratios taken as a scale.
  double max_aspect_difference = 0.005;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// A camera's frames and the rule mapping them to its calibration.
struct FrameFit {
  FrameSizeRule rule = FrameSizeRule::kExact;
  cv::Size frames;      ///< the source's frame size
  cv::Size calibrated;  ///< the calibration's image size
  std::string explanation;  ///< one line for the log: camera, sizes and the rule
};

/// The rule for `frames` (a source's frame size) against `calibrated`.
/// @throws std::runtime_error naming the camera, the source, both sizes and the fix when
/// neither a crop nor a scale explains the difference.
FrameFit FitFramesToCalibration(const std::string& camera, const std::string& source, cv::Size frames,
                                cv::Size calibrated, const FrameFitOptions& options = {});

/// `image` (of size fit.frames) in calibrated pixels: resized for kScale, as it is otherwise.
cv::Mat ApplyFrameFit(const FrameFit& fit, cv::Mat image);

}  // namespace tcap
