#include "common/occupancy/mask_exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>

namespace tcap {

void WriteMaskExr(const std::string& path, const OccupancyMap& map) {
  const int width = map.width(), height = map.height();
  if (width <= 0 || height <= 0) throw std::runtime_error("WriteMaskExr: " + path + ": empty map");
  std::vector<std::pair<std::string, std::vector<float>>> planes;
  for (size_t i = 0; i < map.person_ids().size(); ++i)
    planes.emplace_back("person_" + std::to_string(map.person_ids()[i]), map.TauImage(static_cast<int>(i)));
  if (planes.empty()) planes.emplace_back("background", std::vector<float>(static_cast<size_t>(width) * height, 0.0f));
  try {
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer frame;
    for (auto& [name, plane] : planes) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(plane.data()), sizeof(float),
                                    sizeof(float) * static_cast<size_t>(width)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(height);
  } catch (const std::exception& e) {
    throw std::runtime_error("WriteMaskExr: " + path + ": " + e.what());
  }
}

MaskExrImage ReadMaskExr(const std::string& path) {
  MaskExrImage image;
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    Imf::FrameBuffer frame;
    const size_t pixels = static_cast<size_t>(image.width) * image.height;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
      std::vector<float>& plane = image.channels[it.name()];
      plane.assign(pixels, 0.0f);
      // The slice's base is shifted so that the data window's corner lands on plane[0].
      char* base = reinterpret_cast<char*>(plane.data()) -
                   (static_cast<ptrdiff_t>(window.min.x) + static_cast<ptrdiff_t>(window.min.y) * image.width) *
                       static_cast<ptrdiff_t>(sizeof(float));
      frame.insert(it.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<size_t>(image.width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    throw std::runtime_error("ReadMaskExr: " + path + ": " + e.what());
  }
  return image;
}

std::string MaskExrPath(const std::string& dir, int64_t frame, int camera) {
  char name[64];
  std::snprintf(name, sizeof name, "%06lld_%d.exr", static_cast<long long>(frame), camera);
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace tcap
