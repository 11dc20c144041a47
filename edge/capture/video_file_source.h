#pragma once
/// @file A camera's frames from a video file, decoded by OpenCV's FFmpeg backend (any
/// container and codec Debian's FFmpeg reads: AVI/MJPG, MP4/H.264, MKV/FFV1, ...).

#include <opencv2/videoio.hpp>

#include "edge/capture/frame_source.h"

namespace tcap {

/// Frames of one video file by index. Reading goes forward through the stream (skipped
/// frames are grabbed, not decoded); an index behind the last one read reopens the file and
/// goes forward again, so every index gives the frame it names, whatever the codec's seeking.
/// A frame that cannot be read before the container's frame count is kFailed (truncated or
/// damaged file); past the count, kEnded. FFmpeg skips damaged packets silently, so in a
/// damaged file the frames after the damage can come early; the run then ends short of the
/// container's count, which the kFailed reasons report.
class VideoFileSource : public FrameSource {
 public:
  /// @throws std::runtime_error naming `path` and what to check when it is missing or not a
  /// video the FFmpeg backend can open.
  explicit VideoFileSource(std::string path);

  FrameRead Read(int index) override;
  std::optional<int> FrameCount() const override { return frame_count_; }
  cv::Size ImageSize() const override { return size_; }
  const std::string& Name() const override { return name_; }
  /// The container's frame rate (Hz), when it states one.
  std::optional<double> fps() const { return fps_; }

 private:
  void Open();
  FrameRead Missing(int index) const;

  std::string path_, name_;
  cv::VideoCapture capture_;
  std::optional<int> frame_count_;
  std::optional<double> fps_;
  cv::Size size_;
  int next_ = 0;  ///< index of the frame the next read of capture_ gives
};

}  // namespace tcap
