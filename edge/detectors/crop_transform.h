#pragma once
/// @file The similarity between a network's input pixels and the image: a letterboxed whole
/// frame (MoveNet) or a square crop around a box, possibly rotated (palm detector, hand
/// landmarks). Coordinates are continuous (pixel i covers [i, i + 1)), as the networks
/// report them; ToImagePixel() converts to tcap's pixel convention (OpenCV: the centre of
/// the top-left pixel is (0, 0)).

#include <Eigen/Core>
#include <Eigen/LU>

#include "common/parts/part_observation.h"

namespace cv {
class Mat;
}

namespace tcap {

/// image = offset + scale R(angle) input (continuous coordinates), R the rotation by
/// `angle` (radians; positive turns the input's x axis toward the image's y axis).
struct CropTransform {
  double scale = 1.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double angle = 0.0;

  /// scale R(angle).
  Eigen::Matrix2d Linear() const;
  /// A network-input point (continuous) in image pixels (tcap's convention).
  Eigen::Vector2d ToImagePixel(const Eigen::Vector2d& input) const {
    return offset + Linear() * input - Eigen::Vector2d(0.5, 0.5);
  }
  /// An image pixel (tcap's convention) in network-input coordinates (continuous).
  Eigen::Vector2d ToInput(const Eigen::Vector2d& pixel) const {
    return Linear().inverse() * (pixel + Eigen::Vector2d(0.5, 0.5) - offset);
  }
};

/// The whole `image_width` x `image_height` frame scaled to fit `width` x `height` with
/// its aspect kept, centred, the rest padded (as @vladmandic/human pads MoveNet's input).
CropTransform LetterboxTransform(int image_width, int image_height, int width, int height);

/// The square of side max(w, h) * `margin` centred on `box` (image pixels), turned by
/// `angle` about its centre, sampled to a `size` x `size` input.
CropTransform SquareCropTransform(const PixelBox& box, double margin, int size, double angle = 0.0);

/// The network input `width` x `height` of `image` under `transform` (bilinear; zeros
/// outside the image), same type as `image`.
cv::Mat WarpToInput(const cv::Mat& image, const CropTransform& transform, int width, int height);

}  // namespace tcap
