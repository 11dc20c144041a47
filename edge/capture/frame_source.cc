#include "edge/capture/frame_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "edge/capture/camera_device_source.h"
#include "edge/capture/image_sequence_source.h"
#include "edge/capture/video_file_source.h"

namespace tcap {

std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input) {
  const bool device = !input.empty() && input.size() <= 4 &&
                      std::all_of(input.begin(), input.end(), [](unsigned char c) { return std::isdigit(c); });
  if (device) return std::make_unique<CameraDeviceSource>(std::stoi(input));
  if (input.find('%') != std::string::npos || std::filesystem::is_directory(input)) {
    return std::make_unique<ImageSequenceSource>(input);
  }
  return std::make_unique<VideoFileSource>(input);
}

}  // namespace tcap
