#pragma once
/// @file A camera's frames live from a capture device (V4L2 on Linux), through OpenCV.

#include <opencv2/videoio.hpp>

#include "edge/capture/frame_source.h"

namespace tcap {

/// Live frames of device `index` (/dev/video<index>). A live camera cannot go back or
/// skip ahead: each Read gives the device's next frame and labels it with the index asked
/// for, which must grow. Synchronising several live cameras by index assumes they are
/// triggered together (hardware sync); free-running cameras drift.
class CameraDeviceSource : public FrameSource {
 public:
  /// @throws std::runtime_error naming the device and what to check when it does not open.
  explicit CameraDeviceSource(int index);

  /// @throws std::invalid_argument for an index not above the previous one.
  FrameRead Read(int index) override;
  std::optional<int> FrameCount() const override { return std::nullopt; }
  cv::Size ImageSize() const override { return size_; }
  const std::string& Name() const override { return name_; }

 private:
  std::string name_;
  cv::VideoCapture capture_;
  cv::Size size_;
  int last_ = -1;
};

}  // namespace tcap
