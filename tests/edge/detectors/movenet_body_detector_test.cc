#include "edge/detectors/movenet_body_detector.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(GroupedDetections, SamePersonLimbsScoreOthersZero) {
  Eigen::Matrix3Xd a = Eigen::Matrix3Xd::Zero(3, 17), b = Eigen::Matrix3Xd::Zero(3, 17);
  for (int j = 0; j < 17; ++j) {
    a.col(j) << 10 + j, 20, 0.9;
    b.col(j) << 100 + j, 20, 0.8;
  }
  b(2, 9) = 0.05;  // b's left wrist is too weak to report
  const ViewDetections d = GroupedDetections({a, b}, 0.1, 1.0);
  const SkeletonLayout& layout = Coco17Layout();
  EXPECT_FALSE(DetectionsShapeError(d, layout).has_value());
  EXPECT_EQ(d.candidates[0].size(), 2u);
  EXPECT_EQ(d.candidates[9].size(), 1u);
  EXPECT_EQ(d.candidates[0][1].pixel, Eigen::Vector2d(100, 20));
  for (int l = 0; l < layout.limb_count(); ++l) {
    const auto [ja, jb] = layout.limbs[l];
    const Eigen::MatrixXd& paf = d.pafs[l];
    for (int r = 0; r < paf.rows(); ++r) {
      for (int c = 0; c < paf.cols(); ++c) {
        // Same person: the candidates come from the same source column (x = 10 + j or 100 + j).
        const bool same = (d.candidates[ja][r].pixel.x() < 50) == (d.candidates[jb][c].pixel.x() < 50);
        EXPECT_EQ(paf(r, c), same ? 1.0 : 0.0) << "limb " << l;
      }
    }
  }
}

TEST(MoveNetBodyOptions, NamesTheBadField) {
  MoveNetBodyOptions o;
  try {
    o.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("model_dir"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcap
