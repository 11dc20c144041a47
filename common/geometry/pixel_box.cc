#include "common/geometry/pixel_box.h"

#include <algorithm>
#include <cmath>

namespace tcap {

double PixelBox::Diagonal() const { return std::sqrt(width * width + height * height); }

double IntersectionArea(const PixelBox& a, const PixelBox& b) {
  const double w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const double h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0.0;
}

double IntersectionOverUnion(const PixelBox& a, const PixelBox& b) {
  const double intersection = IntersectionArea(a, b);
  if (intersection <= 0) return 0.0;
  const double union_area = a.Area() + b.Area() - intersection;
  return union_area > 0 ? intersection / union_area : 0.0;
}

}  // namespace tcap
