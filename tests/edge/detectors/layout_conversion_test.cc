#include "edge/detectors/layout_conversion.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "common/skeleton/layout.h"

namespace tcap {
namespace {

TEST(Body25FromCoco17, SharedJointsByNameNeckAndMidHipBetweenTheirPairs) {
  const SkeletonLayout& coco = Coco17Layout();
  const SkeletonLayout& body25 = Body25Layout();
  Eigen::Matrix3Xd k(3, 17);
  for (int j = 0; j < 17; ++j) k.col(j) << 10.0 * j, 100.0 + j, 0.5 + 0.02 * j;
  const Eigen::Matrix3Xd b = Body25FromCoco17(k);
  ASSERT_EQ(b.cols(), 25);
  EXPECT_EQ(b.col(body25.JointIndex("RWrist")), k.col(coco.JointIndex("RWrist")));
  EXPECT_EQ(b.col(body25.JointIndex("LEar")), k.col(coco.JointIndex("LEar")));
  EXPECT_EQ(b.col(body25.JointIndex("Nose")), k.col(coco.JointIndex("Nose")));
  const Eigen::Vector3d ls = k.col(coco.JointIndex("LShoulder")), rs = k.col(coco.JointIndex("RShoulder"));
  const Eigen::Vector3d neck = b.col(body25.JointIndex("Neck"));
  EXPECT_DOUBLE_EQ(neck.x(), 0.5 * (ls.x() + rs.x()));
  EXPECT_DOUBLE_EQ(neck.y(), 0.5 * (ls.y() + rs.y()));
  EXPECT_DOUBLE_EQ(neck.z(), std::min(ls.z(), rs.z()));
  const Eigen::Vector3d lh = k.col(coco.JointIndex("LHip")), rh = k.col(coco.JointIndex("RHip"));
  EXPECT_DOUBLE_EQ(b(0, body25.JointIndex("MidHip")), 0.5 * (lh.x() + rh.x()));
  for (const char* foot : {"LBigToe", "LSmallToe", "LHeel", "RBigToe", "RSmallToe", "RHeel"})
    EXPECT_EQ(b(2, body25.JointIndex(foot)), 0.0) << foot;
  EXPECT_THROW(Body25FromCoco17(Eigen::Matrix3Xd::Zero(3, 25)), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
