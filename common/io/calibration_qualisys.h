#pragma once
/// @file Qualisys QTM calibration files (`.qca.txt`, XML): one `<camera>` element per camera
/// under `<calibration><cameras>`, each with `<fov_video>`, `<transform>` and `<intrinsic>`.

#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// Loads the video cameras of a Qualisys calibration. Conventions of the format, and how
/// each becomes tcap's (checked against Pose2Sim's conversion of its demo file, see README):
/// - name: the camera's `serial` attribute (as Pose2Sim names them).
/// - Kept: cameras whose `model` is absent, "none" or contains "video" (case-insensitive),
///   as Pose2Sim does; marker-only cameras are skipped and, when `skipped` is given, listed
///   in it as `serial (model "...")`.
/// - `<intrinsic>` focalLengthU/V and centerPointU/V are in sub-pixels of 1/64 px; the
///   principal point is relative to the sensor origin, so `<fov_video>` left/top is
///   subtracted. The image size is the `<fov_video>` extent (right - left + 1, bottom - top + 1).
/// - radialDistortion1..3 and tangentalDistortion1..2 are taken as OpenCV's k1, k2, k3, p1,
///   p2 as they are. Pose2Sim divides them by 64; an OpenCV calibration of the demo's own
///   checkerboard photos gives the undivided values (README, "Calibration files").
/// - `<transform>`: (x, y, z) is the camera centre in world millimetres; r11..r33, read row by
///   row, rotate world into Qualisys's camera frame, whose turn by pi about its x axis is
///   OpenCV's (x right, y down, z forward). So cam_from_world R = diag(1, -1, -1) R_qualisys,
///   t = -R centre / 1000 (metres).
/// Cameras are returned sorted by name (lexicographic), the rule of LoadCalibration.
/// @throws IoError naming the file, the camera and the element/attribute for malformed XML,
/// a missing or non-numeric attribute, a duplicate serial, a non-zero `viewrotation` or
/// `skew` (not supported), an invalid camera (e.g. r11..r33 not a rotation), or when no
/// video camera is left.
std::vector<Camera> LoadCalibrationQualisys(const std::string& path, std::vector<std::string>* skipped = nullptr);

}  // namespace tcap
