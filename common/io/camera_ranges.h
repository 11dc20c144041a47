#pragma once
/// @file The physical ranges a calibrated camera must lie in, checked where a calibration
/// enters tcap (every calibration reader, a recording's header): a value outside them is a
/// unit mix-up, a corrupt file or a hostile one, never a real camera, and would otherwise
/// turn into silent garbage (fx = 1e308 overflows every projection).

#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// The ranges of CheckCameraRanges, in the units of the Camera class.
struct CameraRanges {
  /// Image width and height, pixels.
  static constexpr int kMinImageSide = 16, kMaxImageSide = 65536;
  /// Focal lengths fx, fy as a multiple of the longer image side: 0.02 is a 176-degree
  /// pinhole view, 200 a 0.3-degree telescope.
  static constexpr double kMinFocalPerSide = 0.02, kMaxFocalPerSide = 200;
  /// Principal point (cx, cy) as a fraction of the image width, height: up to one image
  /// outside the image on either side (cropped or shifted sensors).
  static constexpr double kMinPrincipalFraction = -1, kMaxPrincipalFraction = 2;
  /// |k1..k6| (radial, rational) and |p1|, |p2| (tangential) of the OpenCV model.
  static constexpr double kMaxRadial = 1000, kMaxTangential = 1;
  /// |t| of cam_from_world, metres: 100 km.
  static constexpr double kMaxTranslation = 1e5;
};

/// Checks `camera` against CameraRanges. `where` prefixes the message (a file path).
/// @throws IoError "<where>: camera "name": <field> = <value> is outside [lo, hi] <unit>
/// (<why>)".
void CheckCameraRanges(const Camera& camera, const std::string& where);

/// CheckCameraRanges for every camera, and no camera name used twice.
/// @throws IoError naming `where`, the camera and the field.
void CheckCalibrationRanges(const std::vector<Camera>& cameras, const std::string& where);

}  // namespace tcap
