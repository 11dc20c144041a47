#pragma once
/// @file What a capture run was made from, written beside its outputs as OUT/inputs.json by
/// `tcap process` and `tcap cluster`: the calibration, every camera's input and frame
/// offset and how its frames were fitted to the calibration, the frame rate and range. The
/// tools that look at a run afterwards (`tcap render`, `tcap report`) read it to find the
/// videos and to map run frames to video frames: run frame f of camera c is input frame
/// f + cameras[c].offset.

#include <string>
#include <vector>

namespace tcap {

/// One camera's input in a run.
struct RunCameraInput {
  std::string name;          ///< the calibration's camera name
  std::string input;         ///< video file, image folder or device number (absolute paths)
  std::string kind;          ///< "video", "images", "device" or "detections"
  int offset = 0;            ///< input frame of run frame 0 (>= 0)
  int frame_width = 0;       ///< size of the input's frames (0: unknown)
  int frame_height = 0;
  /// How those frames map to the calibrated image (FrameSizeRuleName): "exact", "crop"
  /// (pixel coordinates as they are) or "scale" (frames resized to the calibrated size).
  std::string size_rule = "exact";
};

/// The inputs of a run.
struct RunManifest {
  std::string calibration;   ///< the calibration file as given (absolute)
  double fps = 0;            ///< frame rate of the inputs (Hz; 0: unknown)
  int first_frame = 0;       ///< first run frame processed
  int frames = 0;            ///< run frames processed (first_frame .. first_frame + frames - 1)
  std::vector<RunCameraInput> cameras;  ///< in rig order (the recording's camera indices)
};

/// The manifest's file in a run folder: `<run_dir>/inputs.json`.
std::string RunManifestPath(const std::string& run_dir);
/// Writes `manifest` as JSON; creates missing parent folders.
/// @throws IoError when the file cannot be written.
void WriteRunManifest(const std::string& path, const RunManifest& manifest);
/// Reads a manifest written by WriteRunManifest.
/// @throws IoError naming the file and the field for invalid JSON, a missing or mistyped
/// field or a negative offset.
RunManifest ReadRunManifest(const std::string& path);

}  // namespace tcap
