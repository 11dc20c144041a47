#include "edge/capture/camera_device_source.h"

#include <stdexcept>

namespace tcap {

CameraDeviceSource::CameraDeviceSource(int index) : name_("camera device " + std::to_string(index)) {
  if (index < 0 || !capture_.open(index) || !capture_.isOpened()) {
    throw std::runtime_error("CameraDeviceSource: cannot open " + name_ + " (/dev/video" + std::to_string(index) +
                             "); check that the camera is connected, that no other program uses it and that this "
                             "user may read it (group video)");
  }
  size_ = cv::Size(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                   static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)));
}

FrameRead CameraDeviceSource::Read(int index) {
  if (index <= last_) {
    throw std::invalid_argument("CameraDeviceSource::Read: " + name_ + " is live; frame " + std::to_string(index) +
                                " does not follow frame " + std::to_string(last_));
  }
  last_ = index;
  FrameRead out;
  if (!capture_.read(out.image) || out.image.empty()) {
    return {FrameStatus::kFailed, {}, name_ + ": gave no frame " + std::to_string(index) + " (unplugged or stalled?)"};
  }
  out.status = FrameStatus::kOk;
  return out;
}

}  // namespace tcap
