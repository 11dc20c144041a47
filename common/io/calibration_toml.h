#pragma once
/// @file The TOML calibration layout shared by Pose2Sim, Anipose (aniposelib), FreeMoCap and
/// Caliscope: one table per camera,
///
///     [cam01]
///     name = "cam01"
///     size = [1088, 1920]                      # width, height in pixels
///     matrix = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]
///     distortions = [k1, k2, p1, p2]           # OpenCV order; 5 (k3) or 8 also read
///     rotation = [rx, ry, rz]                  # Rodrigues vector of cam_from_world R
///     translation = [tx, ty, tz]               # cam_from_world t, metres
///     fisheye = false
///
/// plus an optional `[metadata]` table, which is ignored.

#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Loads every top-level table except `[metadata]` as a camera (other top-level values are
/// ignored). The camera's name is its `name` field, or the table's key when there is none.
/// `size` may hold integers or integral floats (Pose2Sim writes 1088.0); numbers may be
/// integers or floats. `translation` is read as metres: files in millimetres (Anipose or
/// FreeMoCap with the board measured in mm) must be scaled first. `fisheye` is optional.
/// An all-zero `distortions` is returned as no distortion. Cameras are returned sorted by
/// name (lexicographic), the rule of LoadCalibration.
/// @throws IoError naming the file, the line, the camera table and the field for a TOML
/// syntax error, a missing field, a wrong count or type, non-finite values, a duplicate
/// name, an invalid camera, or `fisheye = true` (tcap's cameras have no fisheye model).
std::vector<Camera> LoadCalibrationToml(const std::string& path);

/// Writes `cameras` in the layout above, one table per camera keyed by its name, plus
/// `[metadata]` with `adjusted = false` and `error = 0.0` (as Pose2Sim writes). Distortion:
/// none is written as four zeros, a zero k3 is dropped, otherwise every coefficient is
/// written. Numbers are written in their shortest exact form, so a reload is lossless.
/// Creates missing parent folders.
/// @throws IoError for a camera named "metadata", two cameras with the same name, or when
/// the file cannot be written.
void SaveCalibrationToml(const std::string& path, const std::vector<Camera>& cameras);

}  // namespace tcap
