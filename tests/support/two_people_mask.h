#pragma once
// A small occupancy map of two people, shared by the mask tests.

#include <cstdint>
#include <vector>

#include "common/occupancy/occupancy_map.h"

namespace tcap::testing_masks {

/// A 40 x 20 mask (160 x 80 image at scale 0.25) of two people: ids 5 and 12.
inline OccupancyMap TwoPeople() {
  std::vector<uint8_t> labels(40 * 20, 0);
  for (int y = 5; y < 15; ++y) {
    for (int x = 5; x < 12; ++x) labels[y * 40 + x] = 1;
    for (int x = 25; x < 33; ++x) labels[y * 40 + x] = 2;
  }
  return OccupancyMap::FromLabels(40, 20, 160, 80, {5, 12}, labels, 16.0);
}

}  // namespace tcap::testing_masks
