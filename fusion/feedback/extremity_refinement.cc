#include "fusion/feedback/extremity_refinement.h"

#include <stdexcept>
#include <string>

namespace tcap {

std::pair<Eigen::Matrix3Xd, std::vector<bool>> CarryRefinement(const Eigen::Matrix3Xd& fitted,
                                                              std::vector<bool> refine, const Skeleton3D& at_fit,
                                                              const Skeleton3D& latest) {
  const Eigen::Index n = fitted.cols();
  if (static_cast<Eigen::Index>(refine.size()) != n || at_fit.joints.cols() != n || latest.joints.cols() != n ||
      at_fit.joints.rows() != 4 || latest.joints.rows() != 4) {
    throw std::invalid_argument("CarryRefinement: " + std::to_string(n) + " fitted joints, " +
                                std::to_string(refine.size()) + " flags, skeletons of " +
                                std::to_string(at_fit.joints.cols()) + " and " + std::to_string(latest.joints.cols()) +
                                " joints (4 rows each expected)");
  }
  Eigen::Matrix3Xd target = Eigen::Matrix3Xd::Zero(3, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!refine[j] || !(at_fit.joints(3, j) > 0) || !(latest.joints(3, j) > 0)) {
      refine[j] = false;
      continue;
    }
    target.col(j) = latest.joints.col(j).head<3>() + (fitted.col(j) - at_fit.joints.col(j).head<3>());
  }
  return {target, refine};
}

}  // namespace tcap
