#include "edge/capture/frame_fit.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace tcap {

const char* FrameSizeRuleName(FrameSizeRule rule) {
  switch (rule) {
    case FrameSizeRule::kExact: return "exact";
    case FrameSizeRule::kCrop: return "crop";
    case FrameSizeRule::kScale: return "scale";
  }
  return "?";
}

void FrameFitOptions::Validate() const {
  if (max_crop_px < 0) throw std::invalid_argument("FrameFitOptions: max_crop_px must be >= 0");
  if (!(max_aspect_difference >= 0)) throw std::invalid_argument("FrameFitOptions: max_aspect_difference must be >= 0");
}

FrameFit FitFramesToCalibration(const std::string& camera, const std::string& source, cv::Size frames,
                                cv::Size calibrated, const FrameFitOptions& options) {
  options.Validate();
  FrameFit fit{FrameSizeRule::kExact, frames, calibrated, ""};
  const std::string sizes = fmt::format("camera {}: {} gives {}x{} frames, the calibration is for {}x{}", camera, source,
                                        frames.width, frames.height, calibrated.width, calibrated.height);
  if (frames == calibrated) {
    fit.explanation = sizes;
    return fit;
  }
  const int dw = frames.width - calibrated.width, dh = frames.height - calibrated.height;
  if (std::abs(dw) <= options.max_crop_px && std::abs(dh) <= options.max_crop_px) {
    fit.rule = FrameSizeRule::kCrop;
    auto edge = [](int d, const char* what, const char* side) {
      return d == 0 ? std::string() : fmt::format("{} {} {} at the {}", std::abs(d), d < 0 ? "fewer" : "more", what, side);
    };
    const std::string cols = edge(dw, "columns", "right"), rows = edge(dh, "rows", "bottom");
    fit.explanation = fmt::format(
        "{}: taken as the calibrated sensor with {}{}{} (an encoder's 16-pixel block alignment); pixel coordinates are "
        "used as they are",
        sizes, cols, !cols.empty() && !rows.empty() ? " and " : "", rows);
    return fit;
  }
  const double aspect = static_cast<double>(frames.width) / frames.height;
  const double calibrated_aspect = static_cast<double>(calibrated.width) / calibrated.height;
  if (std::abs(aspect / calibrated_aspect - 1) <= options.max_aspect_difference) {
    fit.rule = FrameSizeRule::kScale;
    fit.explanation = fmt::format("{}: the same aspect ratio at {:.3f} x the calibrated resolution; frames are resized "
                                  "to {}x{} before detection",
                                  sizes, static_cast<double>(frames.width) / calibrated.width, calibrated.width,
                                  calibrated.height);
    return fit;
  }
  const bool turned = frames.width == calibrated.height && frames.height == calibrated.width;
  throw std::runtime_error(fmt::format(
      "{}: neither a crop of at most {} px nor the same aspect ratio. {}Give the calibration made at the video's "
      "resolution (imgSize / size), or record at the calibrated one",
      sizes, options.max_crop_px,
      turned ? "The frames are turned by 90 degrees (a phone's rotation flag?): rotate the video upright first. " : ""));
}

cv::Mat ApplyFrameFit(const FrameFit& fit, cv::Mat image) {
  if (fit.rule != FrameSizeRule::kScale) return image;
  cv::Mat resized;
  cv::resize(image, resized, fit.calibrated, 0, 0, cv::INTER_AREA);
  return resized;
}

}  // namespace tcap
