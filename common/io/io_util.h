#pragma once
/// @file Internal helpers of common/io shared by the file readers and writers.

#include <string>
#include <vector>

#include "common/geometry/camera.h"

namespace tcap::detail {

/// Creates the folder `path` will be written in (nothing when it has none or it exists).
/// @throws IoError naming `path` and the folder.
void CreateParentFolder(const std::string& path);

/// `s` with ASCII letters in lower case (file extensions, model names).
std::string Lowercase(std::string s);

/// Sorts cameras by name: the rig order every calibration reader gives (FORMAT.md 0).
void SortByName(std::vector<Camera>* cameras);

}  // namespace tcap::detail
