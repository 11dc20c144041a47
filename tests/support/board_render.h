#pragma once
/// @file Test support: calibration boards rendered into cameras (a printed board warped by
/// the homography of its plane), for the board calibration tests.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "calibration/board/board.h"
#include <Eigen/Geometry>
#include <cmath>

#include "calibration/extrinsics/pose_graph.h"
#include "common/geometry/camera.h"

namespace tcap::unit {

/// A board as printed, with the homography from its image pixels to its own frame (metres),
/// measured by finding the board in the flat, sharp picture (so it holds for any layout).
struct FlatBoard {
  cv::Mat image;
  Eigen::Matrix3d metres_from_pixel = Eigen::Matrix3d::Identity();
};

inline FlatBoard DrawFlat(const BoardSpec& spec) {
  FlatBoard flat{DrawBoard(spec, 40, 40)};
  const std::optional<BoardView> view = FindBoard(flat.image, spec);
  EXPECT_TRUE(view.has_value()) << "the flat board must be found";
  if (!view) return flat;
  std::vector<cv::Point2f> metres;
  for (const cv::Point3f& p : view->ObjectPoints(spec)) metres.emplace_back(p.x, p.y);
  cv::cv2eigen(cv::findHomography(view->corners, metres), flat.metres_from_pixel);
  return flat;
}

/// The board seen by an undistorted `camera` from `cam_from_board` (R, t), on grey: drawn
/// at twice the size and averaged down, as a sensor integrates light over its pixels (a
/// single warp would alias the edges and bias the corners by up to 2 px).
inline cv::Mat RenderBoard(const FlatBoard& flat, const Camera& camera, const Eigen::Matrix3d& cam_R_board,
                           const Eigen::Vector3d& cam_t_board) {
  Eigen::Matrix3d plane, twice;
  plane << cam_R_board.col(0), cam_R_board.col(1), cam_t_board;
  twice << 2, 0, 0.5, 0, 2, 0.5, 0, 0, 1;  // pixel centres: x_2 = 2 x + 0.5
  const Eigen::Matrix3d H = twice * camera.K() * plane * flat.metres_from_pixel;
  cv::Mat Hcv, large, image;
  cv::eigen2cv(H, Hcv);
  cv::warpPerspective(flat.image, large, Hcv, cv::Size(2 * camera.width(), 2 * camera.height()), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(120));
  cv::resize(large, image, cv::Size(camera.width(), camera.height()), 0, 0, cv::INTER_AREA);
  return image;
}

/// A ChArUco board big enough for a 4 m ring of cameras (10 cm squares).
inline constexpr const char* kRingBoard = "charuco:8x6:0.1:0.075";

/// world_from_board of capture k of kRingBoard: held about the ring's centre, 1 m up, turned
/// to face a different part of the ring each time and tilted back and forth.
inline RigidTransform BoardInRing(int k) {
  const double yaw = 0.7 * k, tilt = 0.3 * std::sin(1.3 * k);
  // Printed face towards the yaw direction: the board's -z (out of the face) points there.
  const Eigen::Vector3d out(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Matrix3d face = (Eigen::Matrix3d() << -out.y(), 0, -out.x(), out.x(), 0, -out.y(), 0, -1, 0).finished();
  RigidTransform pose;
  pose.R = Eigen::AngleAxisd(tilt, Eigen::Vector3d(-out.y(), out.x(), 0)).toRotationMatrix() * face;
  pose.t = Eigen::Vector3d(0.3 * std::cos(0.9 * k), 0.3 * std::sin(1.1 * k), 1.0) - pose.R * Eigen::Vector3d(0.35, 0.25, 0);
  return pose;
}

}  // namespace tcap::unit
