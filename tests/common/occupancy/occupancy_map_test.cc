#include "common/occupancy/occupancy_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tests/support/front_camera.h"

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

// The distance fields are kept in a box around each mask; tau everywhere must still be what
// the exact Euclidean distance to the mask gives (up to the 5x5 transform's approximation).
TEST(OccupancyMap, TauEverywhereMatchesTheExactDistanceToTheMask) {
  const int w = 60, h = 40, full_w = 240, full_h = 160;  // scale 1/4
  const double falloff = 20.0;                        // 5 mask pixels
  std::vector<uint8_t> labels(w * h, 0);
  for (int y = 5; y < 15; ++y)
    for (int x = 10; x < 18; ++x) labels[y * w + x] = 1;  // person 4: a block
  for (int y = 20; y < 38; ++y) labels[y * w + 40 + (y % 3)] = 2;  // person 9: a thin, ragged line
  const OccupancyMap map = OccupancyMap::FromLabels(w, h, full_w, full_h, {4, 9}, labels, falloff);
  for (int index = 0; index < 2; ++index) {
    const std::vector<float> tau = map.TauImage(index);
    double worst = 0.0;
    int positive = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double nearest = std::numeric_limits<double>::infinity();
        for (int p = 0; p < w * h; ++p) {
          if (labels[p] == index + 1) nearest = std::min(nearest, std::hypot(p % w - x, p / w - y));
        }
        const double expected = std::max(0.0, 1.0 - nearest * 4.0 / falloff);
        const double at_pixel = map.Tau(index, Eigen::Vector2d(4.0 * x + 1.5, 4.0 * y + 1.5));
        EXPECT_FLOAT_EQ(static_cast<float>(at_pixel), tau[y * w + x]) << "Tau and TauImage disagree at " << x << ", " << y;
        worst = std::max(worst, std::abs(at_pixel - expected));
        positive += expected > 0;
      }
    }
    EXPECT_LT(worst, 0.05) << "person " << index;  // DIST_MASK_5 is within 2 % of Euclidean
    EXPECT_GT(positive, 100) << "the test must cover the fall-off";
  }
}

}  // namespace
}  // namespace tcap
