#pragma once
/// @file Where an edge's frames come from: one camera's video file, image sequence or live
/// device, read by frame index so that the cameras of a rig stay synchronised (frame t of
/// every camera shows the same instant; DESIGN.md 1: "for frame t, with C cameras").

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace tcap {

/// What reading one frame gave.
enum class FrameStatus {
  kOk,         ///< the frame, decoded
  kEnded,      ///< past the source's last frame
  kFailed,     ///< the frame exists but could not be read or decoded (damaged file, unplugged camera)
  kWrongSize,  ///< decoded, but not the size the camera's calibration expects (SynchronizedFrameReader)
};

/// "ok", "ended", "failed" or "wrong size". Inline: a binary that names statuses need not
/// link OpenFrameSource, whose sources bring OpenCV's video stack (FFmpeg), which breaks
/// civetweb's /metrics threads.
inline const char* FrameStatusName(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk: return "ok";
    case FrameStatus::kEnded: return "ended";
    case FrameStatus::kFailed: return "failed";
    case FrameStatus::kWrongSize: return "wrong size";
  }
  return "?";
}

/// One frame read: the image (8-bit BGR) when kOk, else empty with the reason.
struct FrameRead {
  FrameStatus status = FrameStatus::kEnded;
  cv::Mat image;
  std::string reason;  ///< why there is no image, naming the source and the frame
};

/// One camera's frames by index, 0 first.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Frame `index` (>= 0). Sources read best in increasing order; live sources only so.
  virtual FrameRead Read(int index) = 0;
  /// How many frames the source holds, when it knows (files: from the container or the
  /// folder listing; live cameras: never).
  virtual std::optional<int> FrameCount() const = 0;
  /// The size of its frames (of the first frame, for image sequences).
  virtual cv::Size ImageSize() const = 0;
  /// What to call it in messages: "video /data/cam0.avi", "images /data/cam1/%06d.jpg", "camera device 0".
  virtual const std::string& Name() const = 0;
};

/// The source a camera's input string names: a non-negative integer is a camera device
/// (CameraDeviceSource), a folder or a printf pattern with '%' an image sequence
/// (ImageSequenceSource), anything else a video file (VideoFileSource).
/// @throws std::runtime_error as the chosen source's constructor does.
std::unique_ptr<FrameSource> OpenFrameSource(const std::string& input);

}  // namespace tcap
