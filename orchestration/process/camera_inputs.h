#pragma once
/// @file Which input feeds which camera of a rig, for `tcap process` and recorded cluster
/// runs: a folder of videos (or of image folders) named after the calibration's cameras, or
/// a list in rig order. A camera without an input is an error that names it; an input no
/// camera takes is said on the log. Nothing is matched silently by position.

#include <ostream>
#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap {

/// One camera's input.
struct CameraInput {
  std::string path;  ///< a video file or an image folder
  std::string kind;  ///< "video" or "images"
  int offset = 0;    ///< rig frame f is the input's frame f + offset
};

/// A name reduced for matching: lower case, letters and digits only, leading zeros of each
/// number dropped ("Cam_01" and "cam1" both give "cam1").
std::string MatchKey(const std::string& name);

/// The inputs of `cameras` (rig order). `inputs` is one folder holding video files or
/// image folders, matched to cameras by name (the file's stem equal to the camera's name,
/// else equal MatchKey()s), or one path per camera in rig order. `offsets` is empty (all
/// 0) or one per camera. The matching is written to `log`, one line per camera.
/// @throws std::runtime_error naming the camera without an input (and what the folder
/// holds) or a count that does not match, with the fix.
std::vector<CameraInput> MatchCameraInputs(const std::vector<Camera>& cameras, const std::vector<std::string>& inputs,
                                           const std::vector<int>& offsets, std::ostream& log);

}  // namespace tcap
