#pragma once
/// @file EasyMocap's 3D keypoint output: one JSON file per frame, a list of
/// {"id": int, "keypoints3d": [[x, y, z, c], ...]}.

#include <string>
#include <vector>

#include "common/skeleton/detections.h"

namespace tcap {

/// Writes the skeletons of one frame as an EasyMocap keypoints3d JSON list (one
/// [x, y, z, confidence] row per joint, 6 decimals: micrometres, well below any capture
/// error). Creates missing parent folders.
/// @throws IoError when a value is not finite (JSON cannot hold NaN) or the file cannot be written.
void WriteKeypoints3D(const std::string& path, const std::vector<Skeleton3D>& skeletons);

/// Reads one EasyMocap keypoints3d JSON file. Rows of 3 values (no confidence) get confidence 1.
/// @throws IoError naming the file and the field (e.g. `[2].keypoints3d[5][1]`) for invalid
/// JSON, a missing `id` or `keypoints3d`, rows of other than 3 or 4 values, rows of mixed
/// length within a person, non-finite values, or an id used twice.
std::vector<Skeleton3D> ReadKeypoints3D(const std::string& path);

/// The file name of frame `frame` in an EasyMocap output folder: 6 digits, "000042.json".
/// @throws IoError for a negative frame.
std::string Keypoints3DFileName(int frame);

/// Reads dir/000000.json, dir/000001.json, ... in order. With `frame_count` = -1 reading stops
/// at the first missing file; otherwise exactly `frame_count` files must exist.
/// @throws IoError for a missing folder, a missing file (when frame_count >= 0) or a bad file.
std::vector<std::vector<Skeleton3D>> ReadKeypoints3DFolder(const std::string& dir, int frame_count = -1);

}  // namespace tcap
