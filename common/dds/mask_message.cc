#include "common/dds/mask_message.h"

namespace tcap {

dds::MaskMessage MaskFromOccupancy(const OccupancyMap& map, const Camera& camera, const dds::Header& header) {
  dds::MaskMessage m;
  m.header = header;
  m.width = map.width();
  m.height = map.height();
  m.full_width = camera.width();
  m.full_height = camera.height();
  m.falloff_px = map.falloff_px();
  m.person_ids = map.person_ids();
  m.labels = map.labels();
  return m;
}

OccupancyMap OccupancyFromMask(const dds::MaskMessage& m) {
  return OccupancyMap::FromLabels(m.width, m.height, m.full_width, m.full_height, m.person_ids, m.labels, m.falloff_px);
}

}  // namespace tcap
