#include "fusion/output/overlay_mosaic.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tcap {
namespace {

TEST(FitTileGrid, PortraitPhonesSideBySideLandscapeInTwoRows) {
  // Four 544 x 960 portrait overlays in 1920 x 1080: one row, 480 x 846 each (scale 0.882).
  const TileGrid portrait = FitTileGrid(4, {544, 960}, {1920, 1080});
  EXPECT_EQ(portrait.columns, 4);
  EXPECT_EQ(portrait.rows, 1);
  EXPECT_EQ(portrait.cell, cv::Size(480, 846));
  // Four 960 x 540 landscape ones: 2 x 2 at full size.
  const TileGrid landscape = FitTileGrid(4, {960, 540}, {1920, 1080});
  EXPECT_EQ(landscape.columns, 2);
  EXPECT_EQ(landscape.rows, 2);
  EXPECT_EQ(landscape.cell, cv::Size(960, 540));
  EXPECT_EQ(landscape.Size(), cv::Size(1920, 1080));
  // Small tiles are never enlarged; odd sizes become even.
  const TileGrid small = FitTileGrid(3, {161, 121}, {1920, 1080});
  EXPECT_EQ(small.cell, cv::Size(160, 120));
  EXPECT_THROW(FitTileGrid(0, {10, 10}, {100, 100}), std::invalid_argument);
}

TEST(TileImages, PlacesEachImageInItsCellWithItsCaption) {
  TileGrid grid;
  grid.columns = 2, grid.rows = 2, grid.cell = {100, 50};
  const cv::Mat red(50, 100, CV_8UC3, cv::Scalar(0, 0, 255)), green(100, 100, CV_8UC3, cv::Scalar(0, 255, 0));
  const cv::Mat mosaic = TileImages({red, green, cv::Mat()}, {"", "cam1"}, grid);
  ASSERT_EQ(mosaic.size(), cv::Size(200, 100));
  EXPECT_EQ(mosaic.at<cv::Vec3b>(25, 50), cv::Vec3b(0, 0, 255));
  // The square green image is fitted to 50 x 50 in the middle of cell 1; black beside it.
  EXPECT_EQ(mosaic.at<cv::Vec3b>(25, 150), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(mosaic.at<cv::Vec3b>(25, 110), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(mosaic.at<cv::Vec3b>(75, 50), cv::Vec3b(0, 0, 0));  // the empty image's cell
  // The caption darkens the top-left corner of cell 1 and writes white on it.
  EXPECT_LT(mosaic.at<cv::Vec3b>(1, 101)[1], 255);
  EXPECT_THROW(TileImages({red, red, red, red, red}, {}, grid), std::invalid_argument);
}

TEST(SheetFrames, EvenlySpacedWithBothEnds) {
  EXPECT_EQ(SheetFrames(100, 6), (std::vector<int>{0, 20, 40, 59, 79, 99}));
  EXPECT_EQ(SheetFrames(3, 6), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(SheetFrames(10, 1), (std::vector<int>{5}));
  EXPECT_TRUE(SheetFrames(10, 0).empty());
  EXPECT_TRUE(SheetFrames(0, 4).empty());
}

}  // namespace
}  // namespace tcap
