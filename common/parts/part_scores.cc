#include "common/parts/part_scores.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

std::string_view BodyPartName(BodyPart part) {
  switch (part) {
    case BodyPart::kLeftHand: return "left_hand";
    case BodyPart::kRightHand: return "right_hand";
    case BodyPart::kFace: return "face";
  }
  return "unknown";
}

int BodyPartKeypointCount(BodyPart part) { return part == BodyPart::kFace ? 68 : 21; }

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

double CrossModalityScore(const Eigen::Matrix2Xd& regressed, const Eigen::Matrix3Xd& detected, double diag) {
  if (regressed.cols() != detected.cols()) {
    throw std::invalid_argument("CrossModalityScore: " + std::to_string(regressed.cols()) + " regressed vs " +
                                std::to_string(detected.cols()) + " detected keypoints");
  }
  if (!(diag > 0)) throw std::invalid_argument("CrossModalityScore: diag must be > 0");
  double sum = 0.0;
  int shared = 0;
  for (int j = 0; j < detected.cols(); ++j) {
    if (!(detected(2, j) > 0)) continue;
    sum += std::max(0.0, 1.0 - 2.0 * (regressed.col(j) - detected.col(j).head<2>()).norm() / diag);
    ++shared;
  }
  return shared > 0 ? sum / shared : 0.0;
}

double CrossScaleScore(const Eigen::Vector2d& body_wrist, const Eigen::Vector2d& hand_wrist, double diag) {
  if (!(diag > 0)) throw std::invalid_argument("CrossScaleScore: diag must be > 0");
  return std::max(0.0, 1.0 - 2.0 * (body_wrist - hand_wrist).norm() / diag);
}

}  // namespace tcap
