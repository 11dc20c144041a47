#include "common/io/camera_ranges.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/io/io_error.h"

namespace tcap {
namespace {

// Throws unless lo <= value <= hi (NaN fails too).
void InRange(const std::string& prefix, const std::string& field, double value, double lo, double hi,
             const std::string& unit_and_why) {
  if (value >= lo && value <= hi) return;
  throw IoError(fmt::format("{}: {} = {:g} is outside [{:g}, {:g}] {}", prefix, field, value, lo, hi, unit_and_why));
}

}  // namespace

void CheckCameraRanges(const Camera& camera, const std::string& where) {
  using R = CameraRanges;
  const std::string prefix = where + ": camera \"" + camera.name() + "\"";
  const double w = camera.width(), h = camera.height();
  const std::string side_why = "pixels (a real camera image; check the image size fields)";
  InRange(prefix, "image width", w, R::kMinImageSide, R::kMaxImageSide, side_why);
  InRange(prefix, "image height", h, R::kMinImageSide, R::kMaxImageSide, side_why);
  const double side = std::max(w, h);
  const std::string focal_why = fmt::format(
      "pixels ({:g} to {:g} times the longer image side {:g}: a 176-degree to 0.3-degree view; is K in pixels?)",
      R::kMinFocalPerSide, R::kMaxFocalPerSide, side);
  const Eigen::Matrix3d& K = camera.K();
  InRange(prefix, "fx (K[0][0])", K(0, 0), R::kMinFocalPerSide * side, R::kMaxFocalPerSide * side, focal_why);
  InRange(prefix, "fy (K[1][1])", K(1, 1), R::kMinFocalPerSide * side, R::kMaxFocalPerSide * side, focal_why);
  InRange(prefix, "skew (K[0][1])", K(0, 1), -K(0, 0), K(0, 0), "pixels (at most fx)");
  const std::string pp_why = "pixels (the principal point lies within one image of the image)";
  InRange(prefix, "cx (K[0][2])", K(0, 2), R::kMinPrincipalFraction * w, R::kMaxPrincipalFraction * w, pp_why);
  InRange(prefix, "cy (K[1][2])", K(1, 2), R::kMinPrincipalFraction * h, R::kMaxPrincipalFraction * h, pp_why);
  // OpenCV order: k1 k2 p1 p2 [k3 [k4 k5 k6]].
  static const char* const kNames[] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  const std::vector<double>& d = camera.distortion();
  for (size_t i = 0; i < d.size() && i < 8; ++i) {
    const bool tangential = i == 2 || i == 3;
    const double bound = tangential ? R::kMaxTangential : R::kMaxRadial;
    InRange(prefix, std::string("distortion ") + kNames[i], d[i], -bound, bound,
            "(OpenCV model coefficients of real lenses are far smaller)");
  }
  for (int i = 0; i < 3; ++i) {
    InRange(prefix, fmt::format("translation t[{}]", i), camera.t()(i), -R::kMaxTranslation, R::kMaxTranslation,
            "metres (is the calibration in millimetres?)");
  }
}

void CheckCalibrationRanges(const std::vector<Camera>& cameras, const std::string& where) {
  std::set<std::string> names;
  for (const Camera& camera : cameras) {
    if (!names.insert(camera.name()).second) {
      throw IoError(where + ": camera \"" + camera.name() + "\" is defined twice (camera names must differ)");
    }
    CheckCameraRanges(camera, where);
  }
}

}  // namespace tcap
