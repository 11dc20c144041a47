#pragma once
/// @file Axis-aligned image boxes (pixels) and their overlap: the RoIs of hands and faces,
/// and the boxes of non-maximum suppression.

#include <Eigen/Core>

namespace tcap {

/// An axis-aligned image box (pixels): top-left corner and size.
struct PixelBox {
  double x = 0, y = 0, width = 0, height = 0;
  /// sqrt(w^2 + h^2), the "diag" of Eqs. 2 and 3.
  double Diagonal() const;
  double Area() const { return width * height; }
  Eigen::Vector2d Centre() const { return {x + 0.5 * width, y + 0.5 * height}; }
  /// Whether `p` lies in the box, edges included.
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= x && p.x() <= x + width && p.y() >= y && p.y() <= y + height;
  }
};

/// Area (px^2) of the intersection of two boxes (0 when they do not overlap).
double IntersectionArea(const PixelBox& a, const PixelBox& b);
/// Intersection over union of two boxes (0 when either is empty).
double IntersectionOverUnion(const PixelBox& a, const PixelBox& b);

}  // namespace tcap
