#pragma once
/// @file Internal helpers of common/io shared by the file readers and writers.

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap::detail {

/// Size bounds of the files the readers load whole: far above any real file of the kind, so
/// only a wrong path (a device, a video, a disk image) or a hostile file reaches them.
inline constexpr std::uintmax_t kMaxCalibrationFileBytes = std::uintmax_t{16} << 20;  ///< 16 MiB
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{256} << 20;        ///< 256 MiB
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{1} << 30;          ///< 1 GiB

/// Checks that `path` is a regular file (not a folder, device or pipe: /dev/zero never
/// ends) of at most `max_bytes`, before a reader loads it whole. `what` names the kind of
/// file for the message ("calibration file", "JSON file").
/// @throws IoError naming the file, what it is instead, or its size and the limit.
void RequireRegularFile(const std::string& path, std::uintmax_t max_bytes, const std::string& what);

/// Creates the folder `path` will be written in (nothing when it has none or it exists).
/// @throws IoError naming `path` and the folder.
void CreateParentFolder(const std::string& path);

/// `s` with ASCII letters in lower case (file extensions, model names).
std::string Lowercase(std::string s);

/// Sorts cameras by name: the rig order every calibration reader gives (FORMAT.md 0).
void SortByName(std::vector<Camera>* cameras);

}  // namespace tcap::detail
