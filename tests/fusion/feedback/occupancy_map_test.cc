#include "fusion/feedback/occupancy_map.h"

#include <gtest/gtest.h>

#include "tests/common/front_camera.h"

namespace tcap {
namespace {


// A square facing the camera at depth z covering image x in [x0, x1] and y in [y0, y1].
void Square(double x0, double x1, double y0, double y1, double z, Eigen::Matrix3Xd* v, Eigen::Matrix3Xi* f) {
  const auto back = [&](double x, double y) { return Eigen::Vector3d((x - 100) / 100 * z, (y - 50) / 100 * z, z); };
  v->resize(3, 4);
  v->col(0) = back(x0, y0);
  v->col(1) = back(x1, y0);
  v->col(2) = back(x1, y1);
  v->col(3) = back(x0, y1);
  f->resize(3, 2);
  f->col(0) << 0, 1, 2;
  f->col(1) << 0, 2, 3;
}

TEST(OccupancyMap, TauIsOneInsideAndFallsOffLinearlyOutside) {
  Eigen::Matrix3Xd v;
  Eigen::Matrix3Xi f;
  Square(40, 80, 20, 80, 2.0, &v, &f);
  OccupancyOptions options;
  options.scale = 0.5;
  options.falloff_px = 20;
  const OccupancyMap map = OccupancyMap::Render(testing::FrontCamera(100.0, 200, 100), {{7, &v, &f}}, options);
  ASSERT_EQ(map.person_ids(), std::vector<int>({7}));
  EXPECT_EQ(map.width(), 100);
  EXPECT_DOUBLE_EQ(map.Tau(0, {60, 50}), 1.0);
  // 10 full-resolution pixels right of the edge: half way to the fall-off distance (within
  // a mask pixel of quantisation, 2 px here).
  EXPECT_NEAR(map.Tau(0, {90, 50}), 0.5, 0.1);
  EXPECT_DOUBLE_EQ(map.Tau(0, {120, 50}), 0.0);
  EXPECT_DOUBLE_EQ(map.Tau(0, {-5, 50}), 0.0);  // outside the image
  EXPECT_DOUBLE_EQ(map.Tau(1, {60, 50}), 0.0);  // no such person
}

TEST(OccupancyMap, TheNearerPersonOwnsTheOverlap) {
  Eigen::Matrix3Xd near_v, far_v;
  Eigen::Matrix3Xi near_f, far_f;
  Square(40, 100, 20, 80, 2.0, &near_v, &near_f);
  Square(80, 160, 20, 80, 4.0, &far_v, &far_f);
  const OccupancyMap map = OccupancyMap::Render(testing::FrontCamera(100.0, 200, 100), {{1, &far_v, &far_f}, {2, &near_v, &near_f}}, {});
  // At x = 90 both squares cover the pixel; the nearer (person 2) is drawn there.
  EXPECT_DOUBLE_EQ(map.Tau(1, {90, 50}), 1.0);
  EXPECT_LT(map.Tau(0, {90, 50}), 1.0);
  EXPECT_DOUBLE_EQ(map.Tau(0, {140, 50}), 1.0);

  ViewDetections detections = ViewDetections::Empty(2, 0);
  detections.candidates[0].push_back({Eigen::Vector2d(90, 50), 0.9, {}});
  detections.candidates[1].push_back({Eigen::Vector2d(140, 50), 0.9, {}});
  AttachOccupancy(map, &detections);
  EXPECT_EQ(detections.tau_person_ids, std::vector<int>({1, 2}));
  ASSERT_EQ(detections.candidates[0][0].tau.size(), 2u);
  EXPECT_FLOAT_EQ(detections.candidates[0][0].tau[1], 1.0f);
  EXPECT_LT(detections.candidates[0][0].tau[0], 1.0f);
  EXPECT_FLOAT_EQ(detections.candidates[1][0].tau[0], 1.0f);
}

TEST(OccupancyMap, FromLabelsRejectsInconsistentMasks) {
  EXPECT_THROW(OccupancyMap::FromLabels(2, 2, 4, 4, {5}, std::vector<uint8_t>(3, 0), 10), std::invalid_argument);
  EXPECT_THROW(OccupancyMap::FromLabels(2, 2, 4, 4, {5}, std::vector<uint8_t>(4, 2), 10), std::invalid_argument);
  const OccupancyMap map = OccupancyMap::FromLabels(2, 2, 4, 4, {5}, {1, 0, 0, 0}, 10);
  EXPECT_DOUBLE_EQ(map.Tau(0, {0.5, 0.5}), 1.0);
  EXPECT_EQ(map.TauImage(0)[0], 1.0f);
}

}  // namespace
}  // namespace tcap
