#include "edge/capture/synchronized_frame_reader.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tcap {
namespace {

void Require(bool ok, const std::string& field) {
  if (!ok) throw std::invalid_argument("FrameReaderOptions: invalid " + field);
}

std::string SizeText(const cv::Size& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

std::string Camera(int camera, const FrameSource& source) {
  return "camera " + std::to_string(camera) + " (" + source.Name() + ")";
}

}  // namespace

void FrameReaderOptions::Validate() const {
  for (size_t c = 0; c < expected_sizes.size(); ++c) {
    const cv::Size& s = expected_sizes[c];
    Require((s.width > 0 && s.height > 0) || (s.width == 0 && s.height == 0),
            "expected_sizes[" + std::to_string(c) + "] (" + SizeText(s) + "; positive, or 0x0 for no check)");
  }
  Require(first_frame >= 0, "first_frame (negative)");
  Require(max_frames >= -1, "max_frames (-1 for all, else >= 0)");
}

SynchronizedFrameReader::SynchronizedFrameReader(std::vector<std::unique_ptr<FrameSource>> sources,
                                                 FrameReaderOptions options)
    : sources_(std::move(sources)), options_(std::move(options)), next_(options_.first_frame) {
  options_.Validate();
  if (sources_.empty()) throw std::invalid_argument("SynchronizedFrameReader: no frame source");
  for (const auto& s : sources_) {
    if (!s) throw std::invalid_argument("SynchronizedFrameReader: a frame source is null");
  }
  if (!options_.expected_sizes.empty() && options_.expected_sizes.size() != sources_.size()) {
    throw std::invalid_argument("FrameReaderOptions: invalid expected_sizes (" +
                                std::to_string(options_.expected_sizes.size()) + " sizes for " +
                                std::to_string(sources_.size()) + " cameras)");
  }
  stats_.resize(sources_.size());
  if (options_.resize) return;
  for (size_t c = 0; c < options_.expected_sizes.size(); ++c) {
    const cv::Size expected = options_.expected_sizes[c], actual = sources_[c]->ImageSize();
    // A live source may not report its size before its first frame (0x0); each frame is checked anyway.
    if (expected.area() == 0 || actual.area() == 0 || actual == expected) continue;
    throw std::runtime_error(Camera(static_cast<int>(c), *sources_[c]) + " gives " + SizeText(actual) +
                             " frames but its calibration is for " + SizeText(expected) +
                             ": re-calibrate the camera at " + SizeText(actual) +
                             ", or set resize to scale its frames to the calibrated size");
  }
}

FrameRead SynchronizedFrameReader::ReadView(int camera, int index) {
  CameraFrameStats& stats = stats_[camera];
  if (stats.ended_at >= 0) {
    return {FrameStatus::kEnded, {}, sources_[camera]->Name() + ": ended before frame " + std::to_string(stats.ended_at)};
  }
  FrameRead read = sources_[camera]->Read(index);
  if (read.status == FrameStatus::kEnded) stats.ended_at = index;
  if (read.status == FrameStatus::kFailed) ++stats.failed;
  if (read.status != FrameStatus::kOk) return read;

  const cv::Size expected = options_.expected_sizes.empty() ? cv::Size() : options_.expected_sizes[camera];
  if (expected.area() > 0 && read.image.size() != expected) {
    if (!options_.resize) {
      ++stats.wrong_size;
      return {FrameStatus::kWrongSize, {},
              Camera(camera, *sources_[camera]) + " frame " + std::to_string(index) + " is " +
                  SizeText(read.image.size()) + ", its calibration is for " + SizeText(expected) +
                  ": re-calibrate, or set resize to scale frames to the calibrated size"};
    }
    const bool shrink = read.image.cols > expected.width;
    cv::resize(read.image, read.image, expected, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    ++stats.resized;
  }
  ++stats.delivered;
  return read;
}

std::optional<SynchronizedFrame> SynchronizedFrameReader::Next() {
  if (options_.max_frames >= 0 && next_ - options_.first_frame >= options_.max_frames) return std::nullopt;
  SynchronizedFrame frame;
  frame.index = next_;
  bool any_running = false;
  for (int c = 0; c < cameras(); ++c) {
    frame.views.push_back(ReadView(c, next_));
    any_running |= frame.views.back().status != FrameStatus::kEnded;
  }
  if (!any_running) return std::nullopt;
  ++next_;
  return frame;
}

}  // namespace tcap
