#include "edge/detectors/hand_landmark_network.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "edge/detectors/crop_transform.h"

namespace tcap {
namespace {

constexpr int kPoints = 21;

}  // namespace

void HandLandmarkOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument(
        "HandLandmarkOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (model.empty()) throw std::invalid_argument("HandLandmarkOptions.model is empty");
  if (!(crop_margin >= 1.0)) throw std::invalid_argument("HandLandmarkOptions.crop_margin must be >= 1");
  if (!(min_rotation >= 0)) throw std::invalid_argument("HandLandmarkOptions.min_rotation must be >= 0");
}

cv::Mat ColorImage(const ViewFrame& frame, const char* who) {
  if (!frame.image || frame.image->empty()) throw std::invalid_argument(std::string(who) + ": the frame has no image");
  const cv::Mat& image = *frame.image;
  if (image.type() == CV_8UC3) return image;
  if (image.type() == CV_8UC1) {
    cv::Mat color;
    cv::cvtColor(image, color, cv::COLOR_GRAY2BGR);
    return color;
  }
  throw std::invalid_argument(std::string(who) + ": the frame must be 8-bit BGR or grayscale, got OpenCV type " +
                              std::to_string(image.type()));
}

HandLandmarkNetwork::HandLandmarkNetwork(HandLandmarkOptions options)
    : options_((options.Validate(), std::move(options))), network_(options_.model_dir, options_.model) {}

HandLandmarks HandLandmarkNetwork::Run(const ViewFrame& frame, const PixelBox& crop) {
  return RunBatch(frame, {crop}).front();
}

std::vector<HandLandmarks> HandLandmarkNetwork::Forward(const cv::Mat& image, const std::vector<CropTransform>& crops) {
  const NetworkSpec& spec = network_.spec();
  std::vector<cv::Mat> inputs;
  for (const CropTransform& t : crops) inputs.push_back(WarpToInput(image, t, spec.input_width, spec.input_height));
  const std::map<std::string, cv::Mat> out = network_.Run(inputs);
  ++forward_count_;
  std::vector<HandLandmarks> result;
  for (size_t n = 0; n < crops.size(); ++n) {
    const int row = static_cast<int>(n);
    const std::vector<float> lm = BatchRow(out.at("landmarks"), row), wl = BatchRow(out.at("world_landmarks"), row);
    // World landmarks are in the crop's axes: turn x, y back to the image's.
    const Eigen::Matrix2d turn = crops[n].Linear() / crops[n].scale;
    HandLandmarks h;
    for (int k = 0; k < kPoints; ++k) {
      h.image.col(k) << crops[n].ToImagePixel(Eigen::Vector2d(lm[3 * k], lm[3 * k + 1])),
          lm[3 * k + 2] * crops[n].scale;
      h.world.col(k) << turn * Eigen::Vector2d(wl[3 * k], wl[3 * k + 1]), wl[3 * k + 2];
    }
    h.score = BatchRow(out.at("hand_score"), row)[0];
    const double right_as_mirrored = BatchRow(out.at("handedness"), row)[0];
    h.right_hand = options_.mirrored_handedness ? 1.0 - right_as_mirrored : right_as_mirrored;
    result.push_back(h);
  }
  return result;
}

std::vector<HandLandmarks> HandLandmarkNetwork::RunBatch(const ViewFrame& frame, const std::vector<PixelBox>& crops) {
  const std::tuple<int, int, const cv::Mat*> id{frame.frame, frame.view, frame.image};
  if (id != cached_frame_) cache_.clear(), cached_frame_ = id;
  const int size = network_.spec().input_width;
  std::vector<CropKey> missing;
  std::vector<PixelBox> boxes;
  std::vector<CropTransform> upright;
  for (const PixelBox& c : crops) {
    const CropKey key{c.x, c.y, c.width, c.height};
    if (cache_.count(key) || std::find(missing.begin(), missing.end(), key) != missing.end()) continue;
    missing.push_back(key);
    boxes.push_back(c);
    upright.push_back(SquareCropTransform(c, options_.crop_margin, size));
  }
  if (!missing.empty()) {
    const cv::Mat image = ColorImage(frame, "HandLandmarkNetwork");
    std::vector<HandLandmarks> found = Forward(image, upright);
    // Second pass, as MediaPipe's tracker crops from the last landmarks: turn the crop so
    // that the wrist -> middle-finger MCP direction of the first pass points up.
    std::vector<CropTransform> turned;
    std::vector<size_t> which;
    for (size_t i = 0; i < found.size() && options_.rotation_pass; ++i) {
      const Eigen::Vector2d d = found[i].image.col(9).head<2>() - found[i].image.col(0).head<2>();
      const double angle = std::atan2(d.x(), -d.y());
      if (d.norm() < 1e-6 || std::abs(angle) < options_.min_rotation) continue;
      turned.push_back(SquareCropTransform(boxes[i], options_.crop_margin, size, angle));
      which.push_back(i);
    }
    if (!turned.empty()) {
      const std::vector<HandLandmarks> second = Forward(image, turned);
      for (size_t j = 0; j < which.size(); ++j) {
        if (second[j].score >= found[which[j]].score) found[which[j]] = second[j];
      }
    }
    for (size_t i = 0; i < missing.size(); ++i) cache_[missing[i]] = found[i];
  }
  std::vector<HandLandmarks> result;
  for (const PixelBox& c : crops) result.push_back(cache_.at(CropKey{c.x, c.y, c.width, c.height}));
  return result;
}

}  // namespace tcap
