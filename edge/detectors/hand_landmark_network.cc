#include "edge/detectors/hand_landmark_network.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "edge/detectors/crop_transform.h"

namespace tcap {
namespace {

constexpr int kPoints = 21;
constexpr double kPi = 3.14159265358979323846;

// a - b wrapped to (-pi, pi].
double AngleDifference(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d <= -kPi) d += 2 * kPi;
  return d;
}

}  // namespace

double UprightAngle(const HandLandmarks& hand) {
  return AngleToUpright(hand.image.col(9).head<2>() - hand.image.col(0).head<2>()).value_or(0.0);
}

PixelBox HandBoxOfLandmarks(const HandLandmarks& hand, double scale) {
  const double angle = UprightAngle(hand);
  // Axes of the upright hand in the image: across (x) and along toward the wrist (y).
  const Eigen::Vector2d across(std::cos(angle), std::sin(angle)), along(-std::sin(angle), std::cos(angle));
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = -low;
  for (int k = 0; k < kPoints; ++k) {
    const Eigen::Vector2d p = hand.image.col(k).head<2>();
    const Eigen::Vector2d q(p.dot(across), p.dot(along));
    low = low.cwiseMin(q), high = high.cwiseMax(q);
  }
  const Eigen::Vector2d mid = 0.5 * (low + high);
  const Eigen::Vector2d centre = mid.x() * across + mid.y() * along;
  const double side = scale * (high - low).maxCoeff();
  return {centre.x() - 0.5 * side, centre.y() - 0.5 * side, side, side};
}

void HandLandmarkOptions::Validate() const {
  if (model_dir.empty())
    throw std::invalid_argument(
        "HandLandmarkOptions.model_dir is empty: set it to the folder tcap models import wrote");
  if (model.empty()) throw std::invalid_argument("HandLandmarkOptions.model is empty");
  if (!(crop_margin >= 1.0)) throw std::invalid_argument("HandLandmarkOptions.crop_margin must be >= 1");
  if (!(min_rotation >= 0)) throw std::invalid_argument("HandLandmarkOptions.min_rotation must be >= 0");
  if (!(track_min_score >= 0 && track_min_score <= 1))
    throw std::invalid_argument("HandLandmarkOptions.track_min_score must be in [0, 1]");
  if (!(track_box_scale >= 1)) throw std::invalid_argument("HandLandmarkOptions.track_box_scale must be >= 1");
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

std::vector<DetectedBox> HandLandmarkNetwork::TrackedBoxes(const ViewFrame& frame) const {
  // One hand may have been found from two crops (both wrists' RoIs, a palm box and the
  // RoI itself): of boxes overlapping by more than half, the higher score.
  std::vector<DetectedBox> boxes;
  for (const TrackedHand& t : tracked_.Previous(frame)) boxes.push_back({t.box.box, t.box.score, t.angle});
  std::sort(boxes.begin(), boxes.end(), [](const DetectedBox& a, const DetectedBox& b) { return a.score > b.score; });
  std::vector<DetectedBox> kept;
  for (const DetectedBox& b : boxes) {
    if (std::none_of(kept.begin(), kept.end(),
                     [&](const DetectedBox& k) { return IntersectionOverUnion(k.box, b.box) > 0.5; }))
      kept.push_back(b);
  }
  return kept;
}

void HandLandmarkNetwork::UseFrame(const ViewFrame& frame) {
  const std::tuple<int, int, const cv::Mat*> id{frame.frame, frame.view, frame.image};
  if (id == cached_frame_) return;
  cache_.clear();
  hints_.clear();
  cached_frame_ = id;
}

void HandLandmarkNetwork::HintAngle(const ViewFrame& frame, const PixelBox& crop, double angle) {
  UseFrame(frame);
  hints_[CropKey{crop.x, crop.y, crop.width, crop.height}] = angle;
}

double HandLandmarkNetwork::StartAngle(const ViewFrame& frame, const PixelBox& crop) const {
  const auto hint = hints_.find(CropKey{crop.x, crop.y, crop.width, crop.height});
  if (hint != hints_.end()) return hint->second;
  if (!options_.track) return 0.0;
  double angle = 0, best = 1e300;
  for (const TrackedHand& t : tracked_.Previous(frame)) {
    const double d = (t.box.box.Centre() - crop.Centre()).norm();
    if (crop.Contains(t.box.box.Centre()) && d < best) best = d, angle = t.angle;
  }
  return angle;
}

std::vector<HandLandmarks> HandLandmarkNetwork::RunBatch(const ViewFrame& frame, const std::vector<PixelBox>& crops) {
  UseFrame(frame);
  const int size = network_.spec().input_width;
  std::vector<CropKey> missing;
  std::vector<PixelBox> boxes;
  std::vector<double> start_angles;
  std::vector<CropTransform> first;
  for (const PixelBox& c : crops) {
    const CropKey key{c.x, c.y, c.width, c.height};
    if (cache_.count(key) || std::find(missing.begin(), missing.end(), key) != missing.end()) continue;
    missing.push_back(key);
    boxes.push_back(c);
    start_angles.push_back(StartAngle(frame, c));
    first.push_back(SquareCropTransform(c, options_.crop_margin, size, start_angles.back()));
  }
  if (!missing.empty()) {
    const cv::Mat image = ColorImage(frame, "HandLandmarkNetwork");
    std::vector<HandLandmarks> found = Forward(image, first);
    // Second pass, as MediaPipe's tracker crops from the last landmarks: turn the crop so
    // that the wrist -> middle-finger MCP direction of the first pass points up.
    std::vector<CropTransform> turned;
    std::vector<size_t> which;
    for (size_t i = 0; i < found.size() && options_.rotation_pass; ++i) {
      const double angle = UprightAngle(found[i]);
      if (std::abs(AngleDifference(angle, start_angles[i])) < options_.min_rotation) continue;
      turned.push_back(SquareCropTransform(boxes[i], options_.crop_margin, size, angle));
      which.push_back(i);
    }
    if (!turned.empty()) {
      const std::vector<HandLandmarks> second = Forward(image, turned);
      for (size_t j = 0; j < which.size(); ++j) {
        if (second[j].score >= found[which[j]].score) found[which[j]] = second[j];
      }
    }
    for (size_t i = 0; i < missing.size(); ++i) {
      cache_[missing[i]] = found[i];
      if (!options_.track || found[i].score < options_.track_min_score) continue;
      const PixelBox box = HandBoxOfLandmarks(found[i], options_.track_box_scale);
      tracked_.Record(frame, {{box, found[i].score, std::nullopt}, UprightAngle(found[i])});
    }
  }
  std::vector<HandLandmarks> result;
  for (const PixelBox& c : crops) result.push_back(cache_.at(CropKey{c.x, c.y, c.width, c.height}));
  return result;
}

}  // namespace tcap
