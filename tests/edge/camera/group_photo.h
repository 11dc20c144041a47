#pragma once
/// @file Test frames of real people: the group photo of @vladmandic/human's samples.jpg
/// (rows 196 on; several people standing) at 640 x 480, with a calibration of that size and
/// the imported models. Tests skip, saying why, when build/models or the npm folder is absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "common/geometry/camera.h"

namespace tcap::testing_camera {

inline const cv::Size kFrame(640, 480);

/// TCAP_MODEL_DIR overrides the model folder of a default build.
inline std::string ModelDir() {
  const char* env = std::getenv("TCAP_MODEL_DIR");
  return env ? env : (std::filesystem::path(TCAP_SOURCE_DIR) / "build/models").string();
}
inline std::filesystem::path Assets() {
  return std::filesystem::path(TCAP_SOURCE_DIR) / "build/npm/node_modules/@vladmandic/human/assets";
}

#define TCAP_SKIP_WITHOUT_MODELS()                                                                         \
  do {                                                                                                     \
    if (!std::filesystem::is_directory(tcap::testing_camera::ModelDir()))                                  \
      GTEST_SKIP() << tcap::testing_camera::ModelDir() << " absent: run tcap models import";               \
    if (!std::filesystem::is_directory(tcap::testing_camera::Assets()))                                    \
      GTEST_SKIP() << tcap::testing_camera::Assets() << " absent: run scripts/fetch_models.sh";            \
  } while (0)

/// The group photo at kFrame (empty when samples.jpg cannot be read).
inline cv::Mat GroupPhoto() {
  const cv::Mat image = cv::imread((Assets() / "samples.jpg").string());
  if (image.empty()) return image;
  cv::Mat frame;
  cv::resize(image(cv::Rect(0, 196, 1280, 962)), frame, kFrame, 0, 0, cv::INTER_AREA);
  return frame;
}

/// A camera "cam0" at the origin calibrated for `size` frames.
inline Camera Calibrated(cv::Size size = kFrame) {
  Eigen::Matrix3d K;
  K << 500, 0, size.width / 2.0, 0, 500, size.height / 2.0, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> pose = Eigen::Matrix<double, 3, 4>::Zero();
  pose.leftCols<3>().setIdentity();
  return Camera("cam0", K, pose, size.width, size.height);
}

/// A fresh, empty folder `name` under the test temp dir.
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes frames 0..4 of the photo to `dir` as PNG, frame 2 damaged (does not decode) and
/// frame 3 at half size (not the calibration's).
inline void WriteImagesWithBadFrames(const std::filesystem::path& dir, const cv::Mat& photo) {
  cv::Mat small;
  cv::resize(photo, small, {320, 240});
  for (int i : {0, 1, 4}) ASSERT_TRUE(cv::imwrite((dir / ("frame_00" + std::to_string(i) + ".png")).string(), photo));
  std::ofstream(dir / "frame_002.png") << "damaged";
  ASSERT_TRUE(cv::imwrite((dir / "frame_003.png").string(), small));
}

}  // namespace tcap::testing_camera
