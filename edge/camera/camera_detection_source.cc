#include "edge/camera/camera_detection_source.h"

#include <chrono>
#include <ostream>
#include <stdexcept>

#include "common/metrics/stopwatch.h"

namespace tcap {

CameraDetectionSource::CameraDetectionSource(std::unique_ptr<FrameSource> frames,
                                             std::unique_ptr<MoveNetBodyDetector> detector, const Camera& camera,
                                             std::ostream& log)
    : frames_(std::move(frames)), detector_(std::move(detector)), name_(camera.name()), log_(&log) {
  if (!frames_) throw std::invalid_argument("CameraDetectionSource: no frame source");
  if (!detector_) throw std::invalid_argument("CameraDetectionSource: no body detector");
  const cv::Size calibrated(camera.width(), camera.height());
  const cv::Size size = frames_->ImageSize();
  // A live device reports 0 x 0 until its first frame; its frames are checked one by one.
  fit_ = FitFramesToCalibration(camera.name(), frames_->Name(), size.area() > 0 ? size : calibrated, calibrated);
  // The explanation names the camera; the log is the edge's or tcap process's.
  if (fit_.rule != FrameSizeRule::kExact) *log_ << fit_.explanation << "\n";
}

std::optional<ViewDetections> CameraDetectionSource::Detect(int frame) {
  FrameRead read = frames_->Read(frame);
  if (read.status == FrameStatus::kOk && read.image.size() != fit_.frames) {
    read.status = FrameStatus::kWrongSize;
    read.reason = frames_->Name() + " frame " + std::to_string(frame) + " is " + std::to_string(read.image.cols) +
                  "x" + std::to_string(read.image.rows) + ", the camera's frames " + std::to_string(fit_.frames.width) +
                  "x" + std::to_string(fit_.frames.height);
  }
  if (read.status == FrameStatus::kOk) read.image = ApplyFrameFit(fit_, std::move(read.image));
  switch (read.status) {
    case FrameStatus::kOk: break;
    case FrameStatus::kEnded: return std::nullopt;
    case FrameStatus::kFailed: ++skips_.failed; break;
    case FrameStatus::kWrongSize: ++skips_.wrong_size; break;
  }
  if (read.status != FrameStatus::kOk) {
    *log_ << "camera " << name_ << ": skipping frame " << frame << " (" << FrameStatusName(read.status) << "): " << read.reason
          << "\n";
    return std::nullopt;
  }
  const auto t0 = std::chrono::steady_clock::now();
  BodyDetections found = detector_->Detect(read.image);
  detect_ms_.Add(MillisecondsSince(t0));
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
