#pragma once
/// @file Camera calibration files: the 4D-association JSON (FORMAT.md 4), EasyMocap's
/// OpenCV FileStorage layout (intri.yml / extri.yml, or one file holding both), and through
/// calibration_toml.h / calibration_qualisys.h the Pose2Sim/Anipose TOML and Qualisys .qca.txt.
/// Every reader returns cam_from_world in metres with OpenCV camera axes (x right, y down,
/// z forward) and the cameras sorted by name.

#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// The calibration file formats, told apart by extension (case-insensitive).
enum class CalibrationFormat {
  k4DA,       ///< `.json`: the 4D-association JSON
  kOpenCv,    ///< `.yml`, `.yaml`, `.xml`: OpenCV FileStorage in EasyMocap's layout
  kToml,      ///< `.toml`: Pose2Sim / Anipose / FreeMoCap / Caliscope (calibration_toml.h)
  kQualisys,  ///< `.qca.txt`: Qualisys QTM (calibration_qualisys.h), read only
};

/// The format of `path` from its extension. @throws IoError for an unknown extension,
/// listing the known ones.
CalibrationFormat CalibrationFormatOf(const std::string& path);

/// A short name of `format` for messages ("4D-association JSON", "TOML", ...).
std::string CalibrationFormatName(CalibrationFormat format);

/// Loads a rig's calibration in any CalibrationFormat (chosen by extension). Cameras are
/// returned sorted by name, lexicographically (as a std::map orders keys: "cam10" before
/// "cam2"), whatever their order in the file; this is the view order of the detection
/// files.
/// @throws IoError naming the file, the camera and the field for a missing or malformed
/// field, a wrong value count, non-finite values, a value outside the physical ranges of
/// CameraRanges (camera_ranges.h: image size, focal length, principal point, distortion,
/// translation), a camera or JSON key defined twice, nesting deeper than any calibration
/// file has, a file over 16 MiB or not a regular file, or a matrix that is not a rotation;
/// also for an unknown extension.
std::vector<Camera> LoadCalibration(const std::string& path);

/// Writes `cameras` in the format of `path`'s extension: TOML (SaveCalibrationToml),
/// OpenCV FileStorage (SaveCalibrationOpenCv) or 4D-association JSON (SaveCalibration4DA).
/// LoadCalibration reads every written file back to the same cameras.
/// @throws IoError for an unknown extension, for `.qca.txt` (tcap does not write Qualisys
/// files), or as the writer of the format.
void SaveCalibration(const std::string& path, const std::vector<Camera>& cameras);

/// Loads the 4D-association JSON: an object keyed by camera name, each with `K` (9, row-major),
/// `RT` (12, row-major world->camera [R|t]) or `R` (3 Rodrigues or 9) + `T` (3), `imgSize`
/// [W, H] and optional `distCoeff` (4, 5 or 8). The raw K is used: no
/// getOptimalNewCameraMatrix adjustment (FORMAT.md 4 explains the < 1 px difference).
/// @throws IoError as LoadCalibration.
std::vector<Camera> LoadCalibration4DA(const std::string& path);

/// Loads EasyMocap's OpenCV layout: `names`, and per camera `K_<name>` (3x3), optional
/// `dist_<name>` (1x4, 1x5 or 1x8), `Rot_<name>` (3x3) or `R_<name>` (3x1 Rodrigues),
/// `T_<name>` (3x1) and the image size `W_<name>`, `H_<name>`. When `path` is named
/// intri.* the keys are also looked up in extri.* beside it, and vice versa. An all-zero
/// distortion is returned as no distortion (it is the same lens model).
/// @throws IoError as LoadCalibration; a missing image size asks the user to add W_/H_.
std::vector<Camera> LoadCalibrationOpenCv(const std::string& path);

/// Writes `cameras` to one OpenCV FileStorage file (format from the extension: .yml,
/// .yaml or .xml) in the layout LoadCalibrationOpenCv reads, intrinsic and extrinsic keys
/// together; creates missing parent folders. Camera names must be usable in keys
/// (letters, digits, '_' and '-').
/// @throws IoError when a name is unusable or the file cannot be written.
void SaveCalibrationOpenCv(const std::string& path, const std::vector<Camera>& cameras);

/// Writes `cameras` as the 4D-association JSON that LoadCalibration4DA reads: per camera
/// `K` (9, row-major), `RT` (12, row-major cam_from_world), `imgSize` and, when the camera
/// has distortion, `distCoeff`. Creates missing parent folders.
/// @throws IoError for two cameras with the same name or when the file cannot be written.
void SaveCalibration4DA(const std::string& path, const std::vector<Camera>& cameras);

}  // namespace tcap
