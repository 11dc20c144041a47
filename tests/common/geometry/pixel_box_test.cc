#include "common/geometry/pixel_box.h"

#include <gtest/gtest.h>

namespace tcap {
namespace {

TEST(PixelBox, IntersectionOverUnion) {
  const PixelBox a{0, 0, 10, 10}, b{5, 0, 10, 10}, c{20, 20, 5, 5};
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, a), 1.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, b), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, c), 0.0);
  EXPECT_DOUBLE_EQ(PixelBox({0, 0, 3, 4}).Diagonal(), 5.0);
}

TEST(PixelBox, IntersectionAreaOfTouchingAndEmptyBoxesIsZero) {
  const PixelBox a{0, 0, 10, 10}, touching{10, 0, 5, 5}, empty{2, 2, 0, 0};
  EXPECT_DOUBLE_EQ(IntersectionArea(a, touching), 0.0);
  EXPECT_DOUBLE_EQ(IntersectionArea(a, PixelBox{8, 8, 4, 4}), 4.0);
  EXPECT_DOUBLE_EQ(IntersectionOverUnion(a, empty), 0.0);
}

TEST(PixelBox, ContainsItsEdgesAndCentre) {
  const PixelBox box{1, 2, 4, 6};
  EXPECT_TRUE(box.Contains({1, 2}));
  EXPECT_TRUE(box.Contains({5, 8}));
  EXPECT_FALSE(box.Contains({5.01, 8}));
  EXPECT_EQ(box.Centre(), Eigen::Vector2d(3, 5));
  EXPECT_DOUBLE_EQ(box.Area(), 24.0);
}

}  // namespace
}  // namespace tcap
