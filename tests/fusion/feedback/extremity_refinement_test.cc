#include "fusion/feedback/extremity_refinement.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap {
namespace {

Skeleton3D Skeleton(double x) {
  Skeleton3D s;
  s.id = 3;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  for (int j = 0; j < 25; ++j) s.joints.col(j) << x + 0.01 * j, 0.5, 1.0, 0.9;
  return s;
}

TEST(CarryRefinement, TheFittedOffsetMovesToTheLatestFrame) {
  const Skeleton3D at_fit = Skeleton(0.0);
  Skeleton3D latest = Skeleton(0.1);  // the person moved 10 cm since the fitted frame
  latest.joints(3, 0) = 0;            // the nose is not estimated now
  Eigen::Matrix3Xd fitted = at_fit.joints.topRows<3>();
  fitted.col(4) += Eigen::Vector3d(0.0, 0.02, -0.01);  // the fitted right wrist
  fitted.col(0) += Eigen::Vector3d(0.03, 0.0, 0.0);
  std::vector<bool> refine(25, false);
  refine[4] = refine[0] = true;
  const auto [target, applied] = CarryRefinement(fitted, refine, at_fit, latest);
  EXPECT_TRUE(applied[4]);
  EXPECT_FALSE(applied[0]) << "a joint the latest skeleton lacks is not refined";
  EXPECT_FALSE(applied[7]) << "unflagged joints stay unflagged";
  EXPECT_TRUE(target.col(4).isApprox(latest.joints.col(4).head<3>() + Eigen::Vector3d(0.0, 0.02, -0.01)));
}

TEST(CarryRefinement, MismatchedSizesAreRefused) {
  EXPECT_THROW(CarryRefinement(Eigen::Matrix3Xd::Zero(3, 24), std::vector<bool>(25), Skeleton(0), Skeleton(0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tcap
