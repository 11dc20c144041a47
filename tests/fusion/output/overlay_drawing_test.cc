// Overlay drawing against known answers: a front camera (world = camera frame) looking at
// hand-placed skeletons, parts and a posed built-in body.
#include "fusion/output/overlay_drawing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/body_model/builtin_model.h"
#include "common/skeleton/body25.h"
#include "tests/support/front_camera.h"

namespace tcap {
namespace {

const cv::Vec3b kBackground(40, 40, 40);

cv::Vec3b Bgr(const cv::Scalar& s) {
  return cv::Vec3b(cv::saturate_cast<uchar>(s[0]), cv::saturate_cast<uchar>(s[1]), cv::saturate_cast<uchar>(s[2]));
}

cv::Vec3b At(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

cv::Point2d ProjectTo(const Camera& camera, const Eigen::Vector3d& X, double scale) {
  Eigen::Vector2d pixel;
  EXPECT_TRUE(camera.Project(X, &pixel));
  return OverlayPixel(pixel, scale);
}

/// A BODY_25 skeleton of track `id`: every joint estimated, on a vertical line at x, 3 m away.
Skeleton3D StickPerson(int id, double x) {
  Skeleton3D s;
  s.id = id;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  for (int j = 0; j < 25; ++j) s.joints.col(j) << x, -0.8 + 0.06 * j, 3.0, 1.0;
  return s;
}

TEST(OverlayOptions, ValidateNamesTheField) {
  OverlayOptions o;
  EXPECT_NO_THROW(o.Validate());
  o.scale = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scale"), std::string::npos);
  }
  o = OverlayOptions();
  o.mesh_opacity = 1.5;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  o = OverlayOptions();
  o.line_width = 0;
  EXPECT_THROW(o.Validate(), std::invalid_argument);
  EXPECT_EQ(ParseMeshStyle("wire"), MeshStyle::kWire);
  EXPECT_EQ(ParseMeshStyle("shade"), MeshStyle::kShade);
  EXPECT_EQ(ParseMeshStyle("off"), MeshStyle::kOff);
  EXPECT_FALSE(ParseMeshStyle("solid"));
}

TEST(TrackColour, DistinctPerIdAndStable) {
  for (int a = 0; a < 10; ++a)
    for (int b = a + 1; b < 10; ++b) EXPECT_NE(TrackColour(a), TrackColour(b)) << a << " " << b;
  EXPECT_EQ(TrackColour(3), TrackColour(13));
  EXPECT_EQ(TrackColour(-1), cv::Scalar(160, 160, 160));
}

TEST(DrawSkeleton, JointsTakeTheTrackColourAndTheRestKeepsTheBackground) {
  const Camera camera = testing::FrontCamera(400, 320, 240);
  for (double scale : {1.0, 0.5}) {
    OverlayOptions options;
    options.scale = scale;
    cv::Mat image(cv::Size(static_cast<int>(320 * scale), static_cast<int>(240 * scale)), CV_8UC3,
                  cv::Scalar(kBackground));
    Skeleton3D a = StickPerson(2, -0.5), b = StickPerson(7, 0.5);
    b.joints(3, body25::kRWrist) = 0;  // not estimated: not drawn
    DrawSkeleton(camera, a, &Body25Layout(), options, &image);
    DrawSkeleton(camera, b, &Body25Layout(), options, &image);
    const cv::Point2d a_hip = ProjectTo(camera, a.joints.col(body25::kMidHip).head<3>(), scale);
    const cv::Point2d b_hip = ProjectTo(camera, b.joints.col(body25::kMidHip).head<3>(), scale);
    EXPECT_EQ(At(image, a_hip), Bgr(TrackColour(2))) << "scale " << scale;
    EXPECT_EQ(At(image, b_hip), Bgr(TrackColour(7))) << "scale " << scale;
    // Between the two people and in a corner: untouched.
    EXPECT_EQ(At(image, 0.5 * (a_hip + b_hip)), kBackground);
    EXPECT_EQ(image.at<cv::Vec3b>(image.rows - 1, image.cols - 1), kBackground);
  }
}

TEST(DrawSkeleton, SkipsJointsBehindTheCameraAndDrawsLimbsToParents) {
  const Camera camera = testing::FrontCamera(400, 320, 240);
  OverlayOptions options;
  options.scale = 1.0;
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(kBackground));
  Skeleton3D s;
  s.id = 1;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  s.joints.col(body25::kMidHip) << 0.5, 0.0, 3.0, 1.0;
  s.joints.col(body25::kNeck) << -0.5, 0.0, 3.0, 1.0;     // its parent is MidHip: a horizontal bone
  s.joints.col(body25::kRKnee) << 0.0, 0.0, -2.0, 1.0;    // behind the camera
  DrawSkeleton(camera, s, &Body25Layout(), options, &image);
  // The middle of the bone (the image centre) has the colour; nothing was drawn toward the knee.
  EXPECT_EQ(image.at<cv::Vec3b>(120, 160), Bgr(TrackColour(1)));
  EXPECT_EQ(image.at<cv::Vec3b>(200, 160), kBackground);
}

TEST(DrawSkeleton, WritesTheIdAboveTheHeadNotAboveARaisedHand) {
  const Camera camera = testing::FrontCamera(400, 320, 240);
  OverlayOptions options;
  options.scale = 1.0;
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(kBackground));
  Skeleton3D s;
  s.id = 6;
  s.joints = Eigen::Matrix4Xd::Zero(4, 25);
  s.joints.col(body25::kNose) << 0.0, -0.5, 3.0, 1.0;     // pixel (160, 53)
  s.joints.col(body25::kRWrist) << 0.8, -0.7, 3.0, 1.0;   // pixel (267, 27): higher than the head
  DrawSkeleton(camera, s, &Body25Layout(), options, &image);
  const auto coloured = [&](const cv::Rect& r) {
    cv::Mat mask;
    cv::inRange(image(r), Bgr(TrackColour(6)), Bgr(TrackColour(6)), mask);
    return cv::countNonZero(mask);
  };
  // The head's radius at 3 m is 16 pixels: the label sits in the 20 rows above y = 33.
  EXPECT_GT(coloured(cv::Rect(148, 12, 24, 22)), 10);
  EXPECT_EQ(coloured(cv::Rect(250, 0, 34, 18)), 0);
}

TEST(DrawPart, HandAndFaceKeypointsInTheTintedPersonColour) {
  OverlayOptions options;
  options.scale = 1.0;
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(kBackground));
  PartObservation hand;
  hand.person_id = 4;
  hand.part = BodyPart::kRightHand;
  hand.keypoints = Eigen::Matrix3Xd::Zero(3, 21);
  for (int k = 0; k < 21; ++k) hand.keypoints.col(k) << 40 + 3 * k, 50, 1.0;
  hand.keypoints(2, 20) = 0;  // pinky tip not detected
  hand.keypoints(0, 20) = 300;
  DrawPart(hand, options, &image);
  const cv::Vec3b tint = Bgr(Tint(TrackColour(4), 0.45));
  EXPECT_EQ(image.at<cv::Vec3b>(50, 40), tint);
  EXPECT_EQ(image.at<cv::Vec3b>(50, 300), kBackground);

  PartObservation face;
  face.person_id = 4;
  face.part = BodyPart::kFace;
  face.keypoints = Eigen::Matrix3Xd::Zero(3, 68);
  for (int k = 0; k < 68; ++k) face.keypoints.col(k) << 100 + 2 * (k % 17), 150 + 4 * (k / 17), 1.0;
  DrawPart(face, options, &image);
  EXPECT_EQ(image.at<cv::Vec3b>(150, 110), tint);  // on the jaw chain (landmarks 0..16)
  EXPECT_EQ(image.at<cv::Vec3b>(230, 10), kBackground);

  face.keypoints.conservativeResize(3, 21);
  EXPECT_THROW(DrawPart(face, options, &image), std::invalid_argument);
}

/// The built-in body, upright in the front camera's frame (y down), facing the camera, its
/// pelvis at `pelvis`.
BodyModelParams Facing(const Eigen::Vector3d& pelvis) {
  BodyModelParams params;
  params.pose.col(0) << M_PI, 0, 0;  // model y up -> camera y down, model front (+z) -> toward the camera
  params.transl = pelvis - BuiltinBodyModel().Pose(params, false).joints.col(0);
  return params;
}

TEST(DrawMeshes, ShadeCoversThePelvisInTheNearestPersonsColour) {
  const Camera camera = testing::FrontCamera(300, 320, 240);
  const BodyModel& model = BuiltinBodyModel();
  const Eigen::Vector3d front_pelvis(0, 0, 4), back_pelvis(0.1, 0, 5.5);
  std::vector<FittedPerson> people(2);
  people[0].id = 5, people[0].params = Facing(back_pelvis);
  people[1].id = 1, people[1].params = Facing(front_pelvis);
  const std::vector<OverlayMesh> meshes = PoseOverlayMeshes(model, people);
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[1].id, 1);
  OverlayOptions options;
  options.scale = 1.0;
  options.mesh_opacity = 1.0;  // pure mesh colour: light x colour
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawMeshes(camera, meshes, model.data().faces, model.data().closed_mesh, options, &image);
  const cv::Vec3b pelvis = At(image, ProjectTo(camera, front_pelvis, 1.0));
  const cv::Scalar colour = TrackColour(1);
  // Lit: a common factor in [ambient, 1] times the front person's colour, not the other's.
  const double light = std::max({pelvis[0] / colour[0], pelvis[1] / colour[1], pelvis[2] / colour[2]});
  EXPECT_GT(light, 0.3);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(pelvis[c], light * colour[c], 2.0) << "channel " << c;
  EXPECT_EQ(image.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(image.at<cv::Vec3b>(235, 315), cv::Vec3b(0, 0, 0));
}

TEST(DrawMeshes, BlendsWithOpacityAndWireDrawsOnTheBodyOnly) {
  const Camera camera = testing::FrontCamera(300, 320, 240);
  const BodyModel& model = BuiltinBodyModel();
  std::vector<FittedPerson> people(1);
  people[0].id = 0;
  people[0].params = Facing({0, 0, 4});
  const std::vector<OverlayMesh> meshes = PoseOverlayMeshes(model, people);
  const cv::Point2d pelvis = ProjectTo(camera, {0, 0, 4}, 1.0);
  OverlayOptions options;
  options.scale = 1.0;
  options.mesh_opacity = 0.5;
  cv::Mat shaded(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  DrawMeshes(camera, meshes, model.data().faces, true, options, &shaded);
  // Half frame, half lit colour: id 0's red (blue 64) takes the blue channel from 200 to 100..132.
  const cv::Vec3b p = At(shaded, pelvis);
  EXPECT_GE(p[0], 95);
  EXPECT_LE(p[0], 140);
  EXPECT_EQ(shaded.at<cv::Vec3b>(5, 5), cv::Vec3b(200, 200, 200));

  options.mesh = MeshStyle::kWire;
  cv::Mat wire(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawMeshes(camera, meshes, model.data().faces, true, options, &wire);
  const cv::Rect around(static_cast<int>(pelvis.x) - 10, static_cast<int>(pelvis.y) - 10, 20, 20);
  EXPECT_GT(cv::countNonZero(cv::Mat(wire(around)).reshape(1)), 20);
  EXPECT_EQ(wire.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));

  options.mesh = MeshStyle::kOff;
  cv::Mat off(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawMeshes(camera, meshes, model.data().faces, true, options, &off);
  EXPECT_EQ(cv::countNonZero(off.reshape(1)), 0);
}

TEST(DrawMeshes, ShadeFillsAOnePixelPinhole) {
  // A square annulus 1 m away whose hole is the single pixel (32, 32).
  const Camera camera = testing::FrontCamera(100, 64, 64);
  const double a = 0.1, b = 0.005;
  std::vector<OverlayMesh> meshes(1);
  meshes[0].id = 2;
  meshes[0].vertices.resize(3, 8);
  meshes[0].vertices << -a, a, a, -a, -b, b, b, -b,  //
      -a, -a, a, a, -b, -b, b, b,                    //
      1, 1, 1, 1, 1, 1, 1, 1;
  Eigen::Matrix3Xi faces(3, 8);
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    faces.col(2 * i) << i, j, 4 + j;
    faces.col(2 * i + 1) << i, 4 + j, 4 + i;
  }
  OverlayOptions options;
  options.scale = 1.0;
  options.mesh_opacity = 1.0;
  cv::Mat image(64, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  DrawMeshes(camera, meshes, faces, false, options, &image);
  EXPECT_NE(image.at<cv::Vec3b>(32, 34), cv::Vec3b(0, 0, 0));  // the annulus
  EXPECT_NE(image.at<cv::Vec3b>(32, 32), cv::Vec3b(0, 0, 0));  // its hole, filled
  EXPECT_EQ(image.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));
}

TEST(DrawFrameOverlay, DrawsTheViewsOwnPartsAndRefusesMeshesWithoutFaces) {
  const Camera camera = testing::FrontCamera(400, 320, 240);
  OverlayOptions options;
  options.scale = 1.0;
  FrameOverlay frame;
  frame.layout = &Body25Layout();
  frame.people = {StickPerson(3, 0.0)};
  PartObservation face;
  face.view = 1;
  face.person_id = 3;
  face.part = BodyPart::kFace;
  face.keypoints = Eigen::Matrix3Xd::Zero(3, 68);
  for (int k = 0; k < 68; ++k) face.keypoints.col(k) << 20 + k, 220, 1.0;
  frame.parts = {{}, {face}};
  cv::Mat view0(240, 320, CV_8UC3, cv::Scalar(kBackground)), view1 = view0.clone();
  DrawFrameOverlay(camera, 0, frame, options, &view0);
  DrawFrameOverlay(camera, 1, frame, options, &view1);
  EXPECT_EQ(view0.at<cv::Vec3b>(220, 30), kBackground);
  EXPECT_EQ(view1.at<cv::Vec3b>(220, 30), Bgr(Tint(TrackColour(3), 0.45)));
  EXPECT_EQ(At(view0, ProjectTo(camera, frame.people[0].joints.col(body25::kMidHip).head<3>(), 1.0)),
            Bgr(TrackColour(3)));

  frame.meshes.push_back({0, Eigen::Matrix3Xd::Zero(3, 3)});
  EXPECT_THROW(DrawFrameOverlay(camera, 0, frame, options, &view0), std::invalid_argument);
}

}  // namespace
}  // namespace tcap
