#pragma once
/// @file Visibility masks as OpenEXR images, for inspection (`--dump-masks`): one 32-bit
/// float channel per person, named "person_<id>", holding that person's occupancy tau in
/// [0, 1] at the mask's resolution (OccupancyMap::TauImage).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/occupancy/occupancy_map.h"

namespace tcap {

/// Writes `map` to `path` (ZIP-compressed scanlines). A map without people
/// gets a single all-zero channel "background" so that the file is still a valid image.
/// @throws std::runtime_error when the file cannot be written.
void WriteMaskExr(const std::string& path, const OccupancyMap& map);

/// What ReadMaskExr found: the size and every float channel by name (row-major).
struct MaskExrImage {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;
};

/// Reads an EXR written by WriteMaskExr (any image of float channels).
/// @throws std::runtime_error when the file cannot be read.
MaskExrImage ReadMaskExr(const std::string& path);

/// "<dir>/<frame, 6 digits>_<camera>.exr", the name `--dump-masks` gives a mask.
std::string MaskExrPath(const std::string& dir, int64_t frame, int camera);

}  // namespace tcap
