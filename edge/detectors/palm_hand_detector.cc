#include "edge/detectors/palm_hand_detector.h"

#include <cmath>
#include <stdexcept>

#include "edge/detectors/crop_transform.h"
#include "edge/detectors/hand_landmark_network.h"

namespace tcap {

void PalmDetectorOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("PalmDetectorOptions.") + field);
  };
  require(!model_dir.empty(), "model_dir is empty: set it to the folder tcap models import wrote");
  require(!model.empty(), "model is empty");
  require(roi_margin >= 1.0, "roi_margin must be >= 1");
  require(hand_scale > 0, "hand_scale must be > 0");
  require(finger_shift >= 0, "finger_shift must be >= 0");
  decoder.Validate();
}

PixelBox HandBoxOfPalm(const Palm& palm, double hand_scale, double finger_shift) {
  const double size = palm.size.maxCoeff();
  Eigen::Vector2d direction = palm.keypoints.col(2) - palm.keypoints.col(0);  // wrist -> middle-finger MCP
  direction = direction.norm() > 1e-9 ? direction.normalized() : Eigen::Vector2d(0, -1);
  const Eigen::Vector2d centre = palm.centre + finger_shift * size * direction;
  const double side = hand_scale * size;
  return {centre.x() - 0.5 * side, centre.y() - 0.5 * side, side, side};
}

PalmHandDetector::PalmHandDetector(PalmDetectorOptions options)
    : options_((options.Validate(), std::move(options))), network_(options_.model_dir, options_.model) {
  const NetworkSpec& spec = network_.spec();
  if (spec.input_width != spec.input_height) {
    throw std::runtime_error(network_.onnx_path() + ": the palm detector needs a square input; " + kModelFix);
  }
  anchors_ = PalmAnchors(spec.input_width);
}

std::vector<DetectedBox> PalmHandDetector::Detect(const ViewFrame& frame, const PixelBox& roi) {
  const cv::Mat image = ColorImage(frame, "PalmHandDetector");
  if (!(roi.width > 0 && roi.height > 0)) return {};
  const int size = network_.spec().input_width;
  const CropTransform t = SquareCropTransform(roi, options_.roi_margin, size);
  const std::map<std::string, cv::Mat> out = network_.Run({WarpToInput(image, t, size, size)});
  const std::vector<Palm> palms = DecodePalms(BatchRow(out.at("anchors"), 0), anchors_, size, options_.decoder);
  std::vector<DetectedBox> boxes;
  for (const Palm& palm : palms) {
    const PixelBox in_input = HandBoxOfPalm(palm, options_.hand_scale, options_.finger_shift);
    // Input -> image: the box's corner maps like a point, its size scales.
    const Eigen::Vector2d corner = t.ToImagePixel(Eigen::Vector2d(in_input.x, in_input.y));
    // The crop is not turned, so the palm's direction in the input is its direction in the image.
    boxes.push_back({{corner.x(), corner.y(), t.scale * in_input.width, t.scale * in_input.height}, palm.score,
                     AngleToUpright(palm.keypoints.col(2) - palm.keypoints.col(0))});
  }
  return boxes;
}

}  // namespace tcap
