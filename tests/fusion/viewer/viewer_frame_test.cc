#include "fusion/viewer/viewer_frame.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "common/body_model/builtin_model.h"

namespace tcap::viewer {
namespace {

using nlohmann::json;

Camera TestCamera() {
  Eigen::Matrix3d K;
  K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> cam_from_world;
  cam_from_world << 1, 0, 0, -1, 0, 1, 0, -2, 0, 0, 1, -3;  // R = I, centre (1, 2, 3)
  return Camera("cam0", K, cam_from_world, 640, 480);
}

Skeleton3D TestSkeleton(int id) {
  Skeleton3D s;
  s.id = id;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  for (int j = 0; j < 25; ++j) s.joints.col(j) << 0.1 * j, 1.23456789, -0.5, 0.9;
  s.joints(3, 7) = 0;  // joint 7 not estimated
  return s;
}

TEST(CameraFrustum, CornersAreTheImageCornersAtTheDepth) {
  const ViewerCamera c = CameraFrustum(TestCamera(), 0.5);
  EXPECT_EQ(c.name, "cam0");
  EXPECT_TRUE(c.center.isApprox(Eigen::Vector3d(1, 2, 3)));
  // Pixel (0, 0): ((0 - 320) / 500, (0 - 240) / 500, 1) * 0.5 in the camera, plus the centre.
  EXPECT_TRUE(c.corners[0].isApprox(Eigen::Vector3d(1 - 0.32, 2 - 0.24, 3.5)));
  EXPECT_TRUE(c.corners[2].isApprox(Eigen::Vector3d(1 + 0.32, 2 + 0.24, 3.5)));
  EXPECT_THROW(CameraFrustum(TestCamera(), 0), std::invalid_argument);
}

TEST(ViewerPeople, JoinsSkeletonsAndFitsByIdWithTheMeshOfTheFit) {
  const BodyModel& model = BuiltinBodyModel();
  FittedPerson fit1{1, {}, {}, {}};
  FittedPerson fit2{2, {}, {}, std::vector<Eigen::Vector4d>(25 + 42 + 68, Eigen::Vector4d(0, 0, 1, 1))};
  fit2.params.transl << 1, 0, 0;
  const std::vector<ViewerPerson> people = ViewerPeople({TestSkeleton(1)}, {fit1, fit2}, model);
  ASSERT_EQ(people.size(), 2u);
  EXPECT_EQ(people[0].id, 1);
  EXPECT_EQ(people[0].keypoints.cols(), 25);  // the skeleton's: the fit has no keypoints
  const int mesh_vertices = model.data().faces.maxCoeff() + 1;
  EXPECT_EQ(people[0].vertices.cols(), mesh_vertices);
  EXPECT_EQ(people[1].id, 2);
  EXPECT_EQ(people[1].keypoints.cols(), 25 + 42 + 68);  // a fit alone keeps its keypoints (hands, face)
  EXPECT_TRUE(people[1].vertices.isApprox(model.Pose(fit2.params).vertices.leftCols(mesh_vertices)));
}

TEST(FrameJson, HoldsThePeopleRoundedAndTheNodes) {
  ViewerPerson person{3, TestSkeleton(3).joints, Eigen::Matrix3Xd::Constant(3, 4, 0.123456)};
  person.keypoints(0, 8) = std::numeric_limits<double>::quiet_NaN();
  const json frame = json::parse(FrameJson(42, {person}, {{"fusion", 12.34567, 29.97}}));
  EXPECT_EQ(frame["type"], "frame");
  EXPECT_EQ(frame["frame"], 42);
  ASSERT_EQ(frame["people"].size(), 1u);
  const json& p = frame["people"][0];
  EXPECT_EQ(p["id"], 3);
  ASSERT_EQ(p["keypoints"].size(), 25u);
  EXPECT_DOUBLE_EQ(p["keypoints"][2][1].get<double>(), 1.2346);  // 0.1 mm
  EXPECT_EQ(p["keypoints"][7], json::array({0, 0, 0, 0}));  // not estimated
  EXPECT_EQ(p["keypoints"][8], json::array({0, 0, 0, 0}));  // not finite: JSON has no NaN
  ASSERT_EQ(p["vertices"].size(), 4u);
  EXPECT_DOUBLE_EQ(p["vertices"][3][2].get<double>(), 0.1235);
  ASSERT_EQ(frame["nodes"].size(), 1u);
  EXPECT_EQ(frame["nodes"][0]["name"], "fusion");
  EXPECT_DOUBLE_EQ(frame["nodes"][0]["latency_ms"].get<double>(), 12.3457);
  EXPECT_DOUBLE_EQ(frame["nodes"][0]["fps"].get<double>(), 29.97);
}

TEST(SceneJson, HoldsTheCamerasFacesAndRange) {
  Eigen::Matrix3Xi faces(3, 2);
  faces << 0, 1, 2, 3, 4, 5;
  const json scene = json::parse(SceneJson({CameraFrustum(TestCamera())}, faces, 10, 20, 25));
  EXPECT_EQ(scene["type"], "scene");
  ASSERT_EQ(scene["cameras"].size(), 1u);
  EXPECT_EQ(scene["cameras"][0]["name"], "cam0");
  EXPECT_EQ(scene["cameras"][0]["center"], json::array({1, 2, 3}));
  EXPECT_EQ(scene["cameras"][0]["corners"].size(), 4u);
  EXPECT_EQ(scene["faces"], json::parse("[[0, 2, 4], [1, 3, 5]]"));  // columns are triangles
  EXPECT_EQ(scene["first_frame"], 10);
  EXPECT_EQ(scene["frames"], 20);
  EXPECT_EQ(scene["fps"], 25);
}

}  // namespace
}  // namespace tcap::viewer
