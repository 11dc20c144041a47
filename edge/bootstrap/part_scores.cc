#include "edge/bootstrap/part_scores.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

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
