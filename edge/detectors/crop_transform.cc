#include "edge/detectors/crop_transform.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace tcap {

CropTransform LetterboxTransform(int image_width, int image_height, int width, int height) {
  CropTransform t;
  t.scale = std::max(static_cast<double>(image_width) / width, static_cast<double>(image_height) / height);
  // Centre the image: the padding splits evenly on both sides.
  t.offset = Eigen::Vector2d(0.5 * (image_width - t.scale * width), 0.5 * (image_height - t.scale * height));
  return t;
}

Eigen::Matrix2d CropTransform::Linear() const {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return scale * r;
}

CropTransform SquareCropTransform(const PixelBox& box, double margin, int size, double angle) {
  const double side = std::max(box.width, box.height) * margin;
  // The box is in pixel-centre coordinates; its continuous centre is half a pixel further.
  const Eigen::Vector2d centre(box.x + 0.5 * box.width + 0.5, box.y + 0.5 * box.height + 0.5);
  CropTransform t;
  t.scale = side / size;
  t.angle = angle;
  t.offset = centre - t.Linear() * Eigen::Vector2d::Constant(0.5 * size);
  return t;
}

namespace {

// Bilinear sampling through the inverse map src = A dst + b (continuous coordinates), in
// pixel-index coordinates: src + 0.5 = A (dst + 0.5) + b.
cv::Mat Sample(const cv::Mat& image, const Eigen::Matrix2d& A, const Eigen::Vector2d& b, int width, int height) {
  const Eigen::Vector2d shift = b + A * Eigen::Vector2d(0.5, 0.5) - Eigen::Vector2d(0.5, 0.5);
  const cv::Matx23d src_from_dst(A(0, 0), A(0, 1), shift.x(), A(1, 0), A(1, 1), shift.y());
  cv::Mat out;
  cv::warpAffine(image, out, src_from_dst, cv::Size(width, height), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace

cv::Mat WarpToInput(const cv::Mat& image, const CropTransform& t, int width, int height) {
  if (t.scale <= 2.0) return Sample(image, t.Linear(), t.offset, width, height);
  // Shrinking by more than 2 aliases under bilinear sampling: area-average the part of the
  // image the input covers (the bounding box of its corners) down to about the input's
  // resolution first.
  Eigen::Vector2d lo = t.offset, hi = t.offset;
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(width, 0), Eigen::Vector2d(0, height), Eigen::Vector2d(width, height)}) {
    const Eigen::Vector2d p = t.offset + t.Linear() * corner;
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const cv::Rect covered(cv::Point(static_cast<int>(std::floor(lo.x())), static_cast<int>(std::floor(lo.y()))),
                         cv::Point(static_cast<int>(std::ceil(hi.x())), static_cast<int>(std::ceil(hi.y()))));
  const cv::Rect region = covered & cv::Rect(0, 0, image.cols, image.rows);
  if (region.empty()) return cv::Mat::zeros(height, width, image.type());
  const cv::Size shrunk(std::max(1, static_cast<int>(std::lround(region.width / t.scale))),
                        std::max(1, static_cast<int>(std::lround(region.height / t.scale))));
  cv::Mat small;
  cv::resize(image(region), small, shrunk, 0, 0, cv::INTER_AREA);
  // The same input -> image map in the shrunk region's coordinates (rounding may make the axes differ slightly).
  const Eigen::DiagonalMatrix<double, 2> to_small(static_cast<double>(shrunk.width) / region.width,
                                                  static_cast<double>(shrunk.height) / region.height);
  return Sample(small, to_small * t.Linear(), to_small * (t.offset - Eigen::Vector2d(region.x, region.y)), width,
                height);
}

}  // namespace tcap
