#include "calibration/extrinsics/extrinsics_from_board.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "calibration/extrinsics/pose_graph.h"
#include "calibration/extrinsics/rig_comparison.h"
#include "synthetic/random.h"
#include "tests/support/board_render.h"
#include "tests/support/unit_test_util.h"

namespace tcap {
namespace {

const BoardSpec kBoard = ParseBoardSpec(unit::kRingBoard);

using unit::BoardInRing;

/// The board's corners as each camera sees them (0.2 px noise), where it faces the camera
/// and the corners fall in the image; a camera behind the board sees nothing.
std::vector<BoardCapture> Captures(const std::vector<Camera>& rig, int count) {
  SyntheticRng rng(7);
  const std::vector<cv::Point3f> object = kBoard.ObjectPoints();
  std::vector<BoardCapture> captures;
  for (int k = 0; k < count; ++k) {
    const RigidTransform world_from_board = BoardInRing(k);
    const Eigen::Vector3d face_out = -world_from_board.R.col(2);
    BoardCapture capture(rig.size());
    for (size_t c = 0; c < rig.size(); ++c) {
      const Eigen::Vector3d to_camera = (rig[c].center() - world_from_board.t).normalized();
      if (to_camera.dot(face_out) < 0.35) continue;  // more than ~70 degrees off the face
      BoardView view;
      for (size_t id = 0; id < object.size(); ++id) {
        Eigen::Vector2d pixel;
        const Eigen::Vector3d x = world_from_board * Eigen::Vector3d(object[id].x, object[id].y, 0);
        if (!rig[c].Project(x, &pixel) || !rig[c].InImage(pixel)) continue;
        view.corners.emplace_back(pixel.x() + 0.2 * rng.Gaussian(), pixel.y() + 0.2 * rng.Gaussian());
        view.ids.push_back(static_cast<int>(id));
      }
      if (view.ids.size() >= 6) capture[c] = view;
    }
    captures.push_back(capture);
  }
  return captures;
}

// Six cameras round a ring, a ChArUco board turned through the middle: the rig comes back in
// metres (the board's square gives them) and in the board's world, and a view whose corners
// were misdetected is left out.
TEST(UnitExtrinsicsFromBoard, ASyntheticRingComesBackInTheBoardsWorld) {
  const std::vector<Camera> truth = unit::Rig(6);
  std::vector<BoardCapture> captures = Captures(truth, 30);
  // A misdetection: half of one view's corners a few pixels off.
  for (size_t k = 0; k < captures.size(); ++k)
    if (captures[k][2]) {
      for (size_t i = 0; i < captures[k][2]->corners.size(); i += 2) captures[k][2]->corners[i].x += 6.0f;
      break;
    }
  const BoardExtrinsics result = CalibrateExtrinsicsFromBoard(truth, captures, kBoard);
  const RigComparison cmp = CompareRigs(result.cameras, truth);
  EXPECT_NEAR(cmp.scale, 1.0, 0.002);
  EXPECT_EQ(result.rejected_views[2], 1);
  // The world is the board of the first capture two cameras saw, z out of its face.
  int first = 0;
  while (std::count_if(captures[first].begin(), captures[first].end(), [](const auto& v) { return v.has_value(); }) < 2)
    ++first;
  const RigidTransform board_from_world = BoardInRing(first).Inverse();
  const Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (size_t c = 0; c < truth.size(); ++c) {
    EXPECT_LT(cmp.rotation_deg[c], 0.1) << c;
    EXPECT_LT(cmp.centre_m[c], 0.005) << c;
    EXPECT_LT(result.rms_px[c], 0.4) << c;
    EXPECT_GT(result.views[c], 5) << c;
    const Eigen::Vector3d expected = flip * (board_from_world * truth[c].center());
    EXPECT_LT((result.cameras[c].center() - expected).norm(), 0.01) << c;
  }
}

TEST(UnitExtrinsicsFromBoard, ACameraTheBoardNeverLinksIsNamedWithTheFix) {
  const std::vector<Camera> truth = unit::Rig(4);
  std::vector<BoardCapture> captures = Captures(truth, 20);
  // Camera 3 sees the board only when no other camera does.
  for (BoardCapture& capture : captures) {
    const bool alone = !capture[0] && !capture[1] && !capture[2];
    if (!alone) capture[3].reset();
  }
  captures.push_back({std::nullopt, std::nullopt, std::nullopt, captures[0][0]});
  const std::string message =
      unit::InvalidArgumentMessage([&] { CalibrateExtrinsicsFromBoard(truth, captures, kBoard); });
  EXPECT_NE(message.find("camera \"3\""), std::string::npos) << message;
  EXPECT_NE(message.find("same capture"), std::string::npos) << message;
  EXPECT_NE(message.find("film the board"), std::string::npos) << message;
}

// Pose graph: a pair's flipped estimate (the planar-PnP ambiguity) is outvoted, and the
// chain takes the better-supported path.
TEST(UnitPoseGraph, AFlippedEstimateIsOutvoted) {
  const RigidTransform b_from_a{Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                                Eigen::Vector3d(1.0, 0.0, 0.2)};
  std::vector<std::vector<std::optional<RigidTransform>>> captures;
  for (int k = 0; k < 5; ++k) {
    RigidTransform a_from_object{Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                 Eigen::Vector3d(0.1 * k, 0.0, 3.0)};
    RigidTransform b_from_object = b_from_a * a_from_object;
    if (k == 2) b_from_object.R = b_from_object.R * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    captures.push_back({a_from_object, b_from_object});
  }
  const PoseGraph graph = ChainCameraPoses(captures, 0);
  ASSERT_TRUE(graph.cam_from_reference[1].has_value());
  EXPECT_EQ(graph.support[1], 4);
  EXPECT_EQ(graph.parent[1], 0);
  EXPECT_LT((graph.cam_from_reference[1]->R - b_from_a.R).norm(), 1e-9);
  EXPECT_LT((graph.cam_from_reference[1]->t - b_from_a.t).norm(), 1e-9);
}

}  // namespace
}  // namespace tcap
