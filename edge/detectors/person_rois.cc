#include "edge/detectors/person_rois.h"

#include <algorithm>
#include <stdexcept>

namespace tcap {
namespace {

// COCO-17 indices.
constexpr int kNose = 0, kLeftEye = 1, kRightEye = 2, kLeftEar = 3, kRightEar = 4, kLeftShoulder = 5,
              kRightShoulder = 6, kLeftElbow = 7, kRightElbow = 8, kLeftWrist = 9, kRightWrist = 10, kLeftHip = 11,
              kRightHip = 12;

bool Confident(const Eigen::Matrix3Xd& p, int k, double min_score) { return p(2, k) >= min_score; }
Eigen::Vector2d At(const Eigen::Matrix3Xd& p, int k) { return p.col(k).head<2>(); }

PixelBox Square(const Eigen::Vector2d& centre, double side) {
  return {centre.x() - side / 2, centre.y() - side / 2, side, side};
}

}  // namespace

void PersonRoiOptions::Validate() const {
  if (!(hand_radius_m > 0)) throw std::invalid_argument("PersonRoiOptions.hand_radius_m must be > 0");
  if (!(head_radius_m > 0)) throw std::invalid_argument("PersonRoiOptions.head_radius_m must be > 0");
  if (!(hand_extrapolation >= 0)) throw std::invalid_argument("PersonRoiOptions.hand_extrapolation must be >= 0");
  if (!(min_keypoint_score >= 0 && min_keypoint_score <= 1))
    throw std::invalid_argument("PersonRoiOptions.min_keypoint_score must be in [0, 1]");
  if (!(min_roi_px >= 0)) throw std::invalid_argument("PersonRoiOptions.min_roi_px must be >= 0");
}

std::optional<double> PixelsPerMetre(const Eigen::Matrix3Xd& p, double min_score) {
  if (p.rows() != 3 || p.cols() != 17) throw std::invalid_argument("PixelsPerMetre: expected 3 x 17 COCO-17 keypoints");
  std::optional<double> best;
  auto consider = [&](double px, double metres) { best = std::max(best.value_or(0.0), px / metres); };
  auto pair = [&](int a, int b, double metres) {
    if (Confident(p, a, min_score) && Confident(p, b, min_score)) consider((At(p, a) - At(p, b)).norm(), metres);
  };
  const int torso[] = {kLeftShoulder, kRightShoulder, kLeftHip, kRightHip};
  if (std::all_of(std::begin(torso), std::end(torso), [&](int k) { return Confident(p, k, min_score); }))
    consider((0.5 * (At(p, kLeftShoulder) + At(p, kRightShoulder)) - 0.5 * (At(p, kLeftHip) + At(p, kRightHip))).norm(),
             0.50);
  pair(kLeftShoulder, kRightShoulder, 0.36);
  pair(kLeftEar, kRightEar, 0.15);
  pair(kLeftEye, kRightEye, 0.065);
  if (best && !(*best > 0)) return std::nullopt;
  return best;
}

std::optional<PixelBox> HandRoiOf(const Eigen::Matrix3Xd& p, bool left, const PersonRoiOptions& options,
                                  Eigen::Vector2d* anchor) {
  const int wrist = left ? kLeftWrist : kRightWrist, elbow = left ? kLeftElbow : kRightElbow;
  if (!Confident(p, wrist, options.min_keypoint_score)) return std::nullopt;
  const std::optional<double> ppm = PixelsPerMetre(p, options.min_keypoint_score);
  if (!ppm) return std::nullopt;
  Eigen::Vector2d centre = At(p, wrist);
  if (Confident(p, elbow, options.min_keypoint_score)) centre += options.hand_extrapolation * (At(p, wrist) - At(p, elbow));
  if (anchor) *anchor = At(p, wrist);
  return Square(centre, std::max(options.min_roi_px, 2 * options.hand_radius_m * *ppm));
}

std::optional<PixelBox> HeadRoiOf(const Eigen::Matrix3Xd& p, const PersonRoiOptions& options) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const int k : {kNose, kLeftEye, kRightEye, kLeftEar, kRightEar}) {
    if (!Confident(p, k, options.min_keypoint_score)) continue;
    sum += At(p, k);
    ++n;
  }
  const std::optional<double> ppm = PixelsPerMetre(p, options.min_keypoint_score);
  if (n == 0 || !ppm) return std::nullopt;
  return Square(sum / n, std::max(options.min_roi_px, 2 * options.head_radius_m * *ppm));
}

}  // namespace tcap
