#include "edge/capture/video_file_source.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace tcap {

VideoFileSource::VideoFileSource(std::string path) : path_(std::move(path)), name_("video " + path_) {
  if (!std::filesystem::is_regular_file(path_)) {
    throw std::runtime_error("VideoFileSource: video file " + path_ +
                             " does not exist; check the camera's input path (relative paths are taken from the "
                             "working folder " + std::filesystem::current_path().string() + ")");
  }
  Open();
  const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  if (count >= 1 && std::isfinite(count)) frame_count_ = static_cast<int>(std::lround(count));
  size_ = cv::Size(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                   static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)));
  const double fps = capture_.get(cv::CAP_PROP_FPS);
  if (fps > 0 && std::isfinite(fps)) fps_ = fps;
}

void VideoFileSource::Open() {
  // FFmpeg explicitly: the default backend list would also try GStreamer and read a name
  // with digits as an image sequence.
  if (!capture_.open(path_, cv::CAP_FFMPEG) || !capture_.isOpened()) {
    throw std::runtime_error("VideoFileSource: cannot open " + path_ +
                             " as a video: the file is damaged, empty or in a format FFmpeg does not read; "
                             "check that it plays (ffprobe " + path_ + ") or re-encode it (e.g. to MJPG or H.264)");
  }
  next_ = 0;
}

FrameRead VideoFileSource::Missing(int index) const {
  if (frame_count_ && index < *frame_count_) {
    return {FrameStatus::kFailed, {},
            name_ + ": cannot decode frame " + std::to_string(index) + " of the " + std::to_string(*frame_count_) +
                " the file declares; it is truncated or damaged"};
  }
  return {FrameStatus::kEnded, {}, name_ + ": ended before frame " + std::to_string(index)};
}

FrameRead VideoFileSource::Read(int index) {
  if (index < 0) throw std::invalid_argument("VideoFileSource::Read: negative frame index");
  if (index < next_) Open();
  bool ok = true;
  while (ok && next_ < index) {
    ok = capture_.grab();
    ++next_;
  }
  FrameRead out;
  if (ok) ok = capture_.read(out.image) && !out.image.empty();
  next_ = index + 1;
  if (!ok) return Missing(index);
  out.status = FrameStatus::kOk;
  return out;
}

}  // namespace tcap
