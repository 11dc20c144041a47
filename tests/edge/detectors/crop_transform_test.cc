#include "edge/detectors/crop_transform.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace tcap {
namespace {

// The centroid of a single-channel 8-bit image's intensity.
Eigen::Vector2d Centroid(const cv::Mat& m) {
  const cv::Moments mo = cv::moments(m);
  return {mo.m10 / mo.m00, mo.m01 / mo.m00};
}

TEST(CropTransform, LetterboxCentresTheImage) {
  // 640 x 480 into 256 x 256: scale 2.5, 32 input rows of padding above and below.
  const CropTransform t = LetterboxTransform(640, 480, 256, 256);
  EXPECT_DOUBLE_EQ(t.scale, 2.5);
  EXPECT_EQ(t.ToImagePixel(Eigen::Vector2d(0, 32)), Eigen::Vector2d(-0.5, -0.5));  // the image's outer corner
  EXPECT_EQ(t.ToImagePixel(Eigen::Vector2d(256, 224)), Eigen::Vector2d(639.5, 479.5));
  EXPECT_TRUE(t.ToInput(t.ToImagePixel(Eigen::Vector2d(10, 20))).isApprox(Eigen::Vector2d(10, 20)));
}

TEST(CropTransform, SquareCropAroundABox) {
  const PixelBox box{99.5, 49.5, 100, 50};                     // continuous [100, 200) x [50, 100)
  const CropTransform t = SquareCropTransform(box, 1.5, 224);  // side 150, centred at (150, 75)
  EXPECT_DOUBLE_EQ(t.scale, 150.0 / 224);
  EXPECT_TRUE(t.ToImagePixel(Eigen::Vector2d(112, 112)).isApprox(Eigen::Vector2d(149.5, 74.5)));
  EXPECT_TRUE(t.ToImagePixel(Eigen::Vector2d(0, 0)).isApprox(Eigen::Vector2d(74.5, -0.5)));
}

TEST(CropTransform, WarpPutsImageContentWhereTheTransformSays) {
  for (const double side : {60.0, 600.0}) {  // upsampling, and the area-averaged downsampling path
    cv::Mat image = cv::Mat::zeros(700, 900, CV_8UC1);
    cv::rectangle(image, cv::Rect(400, 300, 20, 20), cv::Scalar(255), cv::FILLED);  // centre (409.5, 309.5)
    const CropTransform t = SquareCropTransform(PixelBox{400 - side / 2, 300 - side / 2, side, side}, 1.0, 64);
    const cv::Mat crop = WarpToInput(image, t, 64, 64);
    ASSERT_EQ(crop.type(), CV_8UC1);
    // Centroid of pixel centres in the crop -> continuous input coordinates (+0.5) -> image.
    const Eigen::Vector2d c = t.ToImagePixel(Centroid(crop) + Eigen::Vector2d(0.5, 0.5));
    EXPECT_NEAR(c.x(), 409.5, 0.05 * side / 10 + 0.3) << side;
    EXPECT_NEAR(c.y(), 309.5, 0.05 * side / 10 + 0.3) << side;
  }
}

TEST(CropTransform, OutsideTheImageIsBlack) {
  const cv::Mat image(100, 100, CV_8UC3, cv::Scalar(200, 200, 200));
  const CropTransform t = SquareCropTransform(PixelBox{-500, -500, 100, 100}, 1.0, 32);
  const cv::Mat crop = WarpToInput(image, t, 32, 32);
  EXPECT_EQ(cv::countNonZero(crop.reshape(1)), 0);
  const CropTransform far = SquareCropTransform(PixelBox{-5000, -5000, 1000, 1000}, 1.0, 32);  // the shrink path
  EXPECT_EQ(cv::countNonZero(WarpToInput(image, far, 32, 32).reshape(1)), 0);
}

}  // namespace
}  // namespace tcap
