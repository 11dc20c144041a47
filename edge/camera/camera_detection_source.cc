#include "edge/camera/camera_detection_source.h"

#include <chrono>
#include <ostream>
#include <stdexcept>

namespace tcap {

CameraDetectionSource::CameraDetectionSource(std::unique_ptr<FrameSource> frames,
                                             std::unique_ptr<MoveNetBodyDetector> detector, const Camera& camera,
                                             std::ostream& log)
    : frames_(std::move(frames)), detector_(std::move(detector)), expected_(camera.width(), camera.height()),
      log_(&log) {
  if (!frames_) throw std::invalid_argument("CameraDetectionSource: no frame source");
  if (!detector_) throw std::invalid_argument("CameraDetectionSource: no body detector");
  const cv::Size size = frames_->ImageSize();
  // A live device reports 0 x 0 until its first frame; its frames are checked one by one.
  if (size.area() > 0 && size != expected_)
    throw std::runtime_error("camera " + camera.name() + ": " + frames_->Name() + " gives " +
                             std::to_string(size.width) + "x" + std::to_string(size.height) +
                             " frames but the calibration is for " + std::to_string(expected_.width) + "x" +
                             std::to_string(expected_.height) +
                             ": give the calibration made at the video's resolution (imgSize)");
}

std::optional<ViewDetections> CameraDetectionSource::Detect(int frame) {
  FrameRead read = frames_->Read(frame);
  if (read.status == FrameStatus::kOk && read.image.size() != expected_) {
    read.status = FrameStatus::kWrongSize;
    read.reason = frames_->Name() + " frame " + std::to_string(frame) + " is " + std::to_string(read.image.cols) +
                  "x" + std::to_string(read.image.rows) + ", the calibration " + std::to_string(expected_.width) +
                  "x" + std::to_string(expected_.height);
  }
  switch (read.status) {
    case FrameStatus::kOk: break;
    case FrameStatus::kEnded: return std::nullopt;
    case FrameStatus::kFailed: ++skips_.failed; break;
    case FrameStatus::kWrongSize: ++skips_.wrong_size; break;
  }
  if (read.status != FrameStatus::kOk) {
    *log_ << "tcap-edge: skipping frame " << frame << " (" << FrameStatusName(read.status) << "): " << read.reason
          << "\n";
    return std::nullopt;
  }
  const auto t0 = std::chrono::steady_clock::now();
  BodyDetections found = detector_->Detect(read.image);
  detect_ms_.Add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  recent_.emplace_back(frame, std::move(read.image));
  if (recent_.size() > kKeptImages) recent_.pop_front();
  return std::move(found.detections);
}

const cv::Mat* CameraDetectionSource::Image(int frame) const {
  for (const auto& [index, image] : recent_)
    if (index == frame) return &image;
  return nullptr;
}

}  // namespace tcap
