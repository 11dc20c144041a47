#include "common/dds/topics.h"

namespace tcap::dds {

std::string CameraPartition(std::string_view camera) {
  constexpr const char* kHex = "0123456789ABCDEF";
  std::string partition = "camera_";
  for (const char c : camera) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                       c == '_' || c == '-';
    if (plain)
      partition += c;
    else
      partition += {'%', kHex[static_cast<unsigned char>(c) >> 4], kHex[static_cast<unsigned char>(c) & 15]};
  }
  return partition;
}

void SetCameraPartition(std::string_view camera, Qos* qos) {
  dds_qset_partition1(qos->get(), CameraPartition(camera).c_str());
}

}  // namespace tcap::dds
