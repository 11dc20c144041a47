#include "common/body_model/smplx_file.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "tests/common/body_model/npz_test_writer.h"
#include "tests/support/io_test_util.h"

namespace tcap {
namespace {

using testing_io::ScratchDir;
using testing_npz::NpzWriter;
using ::testing::AllOf;
using ::testing::HasSubstr;

// A small model in the official file schema: 55 joints with SMPL-X's tree, 120 vertices.
// Vertices 2j and 2j+1 straddle joint j (c_j +- h_j), are fully weighted to it, and
// J_regressor averages them, so the rest joint is c_j. Vertices 110-119 are extras:
// 110-114 follow the head (0.7) and neck (0.3), 115-117 the left wrist and elbow (0.5 each),
// 118-119 the pelvis; only 118-119 have pose correctives.
constexpr int kV = 120;
constexpr int kF = 50;
constexpr int kJ = smplx::kJointCount;
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d JointCenter(int j) { return {0.01 * j - 0.2, 0.03 * (j % 7), -0.015 * (j % 5)}; }
Eigen::Vector3d HalfSpan(int j) { return {0.01, 0.004 * (j % 3), 0.002}; }
Eigen::Vector3d TemplateVertex(int v) {
  if (v < 2 * kJ) return JointCenter(v / 2) + (v % 2 ? -1.0 : 1.0) * HalfSpan(v / 2);
  return {0.02 * (v - 110), 1.5 - 0.01 * (v - 110), 0.05};
}
std::vector<SkinInfluence> Skin(int v) {
  if (v < 2 * kJ) return {{v / 2, 1.0}};
  if (v < 115) return {{smplx::kNeck, 0.3}, {smplx::kHead, 0.7}};
  if (v < 118) return {{smplx::kLeftElbow, 0.5}, {smplx::kLeftWrist, 0.5}};
  return {{smplx::kPelvis, 1.0}};
}
double S(int v, int a, int c) { return 1e-3 * (1 + c) * std::sin(1.0 + v + 3 * a); }           // shapedirs[v][a][c]
double P(int v, int a, int k) { return v >= 118 ? 1e-3 * std::cos(v + 2 * a + 0.1 * k) : 0.0; }  // posedirs[v][a][k]
int Face(int t, int a) { return a == 0 ? (2 * t) % 110 : a == 1 ? (2 * t + 3) % 110 : 110 + t % 10; }
int LandmarkFace(int i) { return (3 * i) % kF; }
Eigen::Vector3d LandmarkBary(int i) { return {0.2 + 0.005 * i, 0.3, 0.5 - 0.005 * i}; }
int ContourFace(int bin, int i) { return (bin + 2 * i) % kF; }
Eigen::Vector3d ContourBary(int bin) { return {0.6 - 0.005 * bin, 0.1 + 0.005 * bin, 0.3}; }

struct Array {
  std::string descr;
  std::vector<int64_t> shape;
  std::vector<double> values;
};
using Arrays = std::map<std::string, Array>;

Arrays ModelArrays(int shape_width) {
  Arrays m;
  auto fill = [&](const std::string& key, const std::string& descr, std::vector<int64_t> shape, auto value) {
    Array a{descr, shape, {}};
    int64_t n = 1;
    for (int64_t d : shape) n *= d;
    for (int64_t i = 0; i < n; ++i) a.values.push_back(value(i));
    m[key] = a;
  };
  fill("v_template", "<f8", {kV, 3}, [](int64_t i) { return TemplateVertex(int(i / 3))(i % 3); });
  fill("f", "<u4", {kF, 3}, [](int64_t i) { return Face(int(i / 3), int(i % 3)); });
  fill("kintree_table", "<i8", {2, kJ}, [](int64_t i) {
    return i >= kJ ? double(i - kJ) : i == 0 ? 4294967295.0 : smplx::Parents()[i];
  });
  fill("J_regressor", "<f8", {kJ, kV}, [](int64_t i) { return i % kV / 2 == i / kV ? 0.5 : 0.0; });
  fill("weights", "<f8", {kV, kJ}, [](int64_t i) {
    for (const SkinInfluence& s : Skin(int(i / kJ))) {
      if (s.joint == i % kJ) return s.weight;
    }
    return 0.0;
  });
  fill("shapedirs", "<f8", {kV, 3, shape_width},
       [&](int64_t i) { return S(int(i / (3 * shape_width)), int(i / shape_width % 3), int(i % shape_width)); });
  fill("posedirs", "<f8", {kV, 3, 486}, [](int64_t i) { return P(int(i / 1458), int(i / 486 % 3), int(i % 486)); });
  fill("hands_meanl", "<f8", {45}, [](int64_t i) { return 0.01 * i; });
  fill("hands_meanr", "<f8", {45}, [](int64_t i) { return -0.01 * i; });
  fill("hands_componentsl", "<f8", {45, 45}, [](int64_t i) { return i % 46 == 0 ? 1.0 : 0.0; });
  fill("lmk_faces_idx", "<i8", {51}, [](int64_t i) { return LandmarkFace(int(i)); });
  fill("lmk_bary_coords", "<f8", {51, 3}, [](int64_t i) { return LandmarkBary(int(i / 3))(i % 3); });
  fill("dynamic_lmk_faces_idx", "<i8", {79, 17}, [](int64_t i) { return ContourFace(int(i / 17), int(i % 17)); });
  fill("dynamic_lmk_bary_coords", "<f8", {79, 17, 3}, [](int64_t i) { return ContourBary(int(i / 51))(i % 3); });
  return m;
}

NpzWriter ModelWriter(const Arrays& arrays) {
  NpzWriter w;
  for (const auto& [key, a] : arrays) w.Add(key, a.descr, a.shape, a.values);
  return w;
}

std::string WriteModel(const ScratchDir& dir, const Arrays& arrays, const std::string& name = "model.npz",
                       bool deflate = false) {
  NpzWriter::Options options;
  options.deflate = deflate;
  ModelWriter(arrays).Write(dir.Path(name), options);
  return dir.Path(name);
}

// Keypoint vertices of the test topology.
SmplxFileOptions TestOptions() {
  SmplxFileOptions o;
  SmplxKeypointVertices& k = o.keypoint_vertices;
  k.nose = 110, k.right_eye = 111, k.left_eye = 112, k.right_ear = 113, k.left_ear = 114;
  k.left_big_toe = 2 * smplx::kLeftFoot, k.left_small_toe = 2 * smplx::kLeftFoot + 1;
  k.left_heel = 2 * smplx::kLeftAnkle, k.right_big_toe = 2 * smplx::kRightFoot;
  k.right_small_toe = 2 * smplx::kRightFoot + 1, k.right_heel = 2 * smplx::kRightAnkle;
  k.left_fingertips = {2 * smplx::kLeftThumb3, 2 * smplx::kLeftIndex3, 2 * smplx::kLeftMiddle3, 2 * smplx::kLeftRing3,
                       2 * smplx::kLeftPinky3};
  k.right_fingertips = {2 * smplx::kRightThumb3, 2 * smplx::kRightIndex3, 2 * smplx::kRightMiddle3,
                        2 * smplx::kRightRing3, 2 * smplx::kRightPinky3};
  return o;
}

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, const std::string& what) {
  EXPECT_LT((actual - expected).norm(), 1e-12) << what << ": " << actual.transpose() << " vs " << expected.transpose();
}

TEST(SmplxFileTest, LoadsTheOfficialLayout) {
  ScratchDir dir;
  const std::string path = WriteModel(dir, ModelArrays(20));
  const BodyModelData d = LoadSmplxModel(path, TestOptions());
  EXPECT_EQ(d.name, path);
  ASSERT_EQ(d.vertex_template.cols(), kV);
  for (int v = 0; v < kV; ++v) ExpectNear(d.vertex_template.col(v), TemplateVertex(v), "vertex");
  ASSERT_EQ(d.faces.cols(), kF);
  for (int t = 0; t < kF; ++t) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(d.faces(a, t), Face(t, a));
  }
  ASSERT_EQ(d.skin.size(), size_t{kV});
  EXPECT_EQ(d.skin[7].size(), 1u);
  EXPECT_EQ(d.skin[7][0].joint, 3);
  ASSERT_EQ(d.skin[116].size(), 2u);
  EXPECT_EQ(d.skin[116][0].joint, smplx::kLeftElbow);
  EXPECT_EQ(d.skin[116][1].weight, 0.5);
  for (int v : {0, 57, 119}) {
    for (int a = 0; a < 3; ++a) {
      for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(d.shape_dirs(3 * v + a, i), S(v, a, i));
        EXPECT_EQ(d.expression_dirs(3 * v + a, i), S(v, a, 10 + i));
      }
    }
  }
  ASSERT_EQ(d.pose_dirs.rows(), 3 * kV);
  ASSERT_EQ(d.pose_dirs.cols(), 486);
  for (int v : {0, 118, 119}) {
    for (int a = 0; a < 3; ++a) {
      for (int k : {0, 1, 200, 485}) EXPECT_EQ(d.pose_dirs(3 * v + a, k), P(v, a, k));
    }
  }
  for (int j = 0; j < kJ; ++j) {
    ExpectNear(d.joint_template.col(j), JointCenter(j), "joint " + std::to_string(j));
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(d.joint_shape_dirs(3 * j + a, 4), 0.5 * (S(2 * j, a, 4) + S(2 * j + 1, a, 4)), 1e-15);
      EXPECT_NEAR(d.joint_expression_dirs(3 * j + a, 4), 0.5 * (S(2 * j, a, 14) + S(2 * j + 1, a, 14)), 1e-15);
    }
  }
  EXPECT_DOUBLE_EQ(d.left_hand_mean(44), 0.44);
  EXPECT_DOUBLE_EQ(d.right_hand_mean(2), -0.02);
  EXPECT_NO_THROW(BodyModel{d});

  SmplxFileOptions named = TestOptions();
  named.name = "neutral";
  named.load_pose_correctives = false;
  const BodyModelData lean = LoadSmplxModel(path, named);
  EXPECT_EQ(lean.name, "neutral");
  EXPECT_EQ(lean.pose_dirs.size(), 0);
}

TEST(SmplxFileTest, ReadsCompressedFilesAndAMinusOneRoot) {
  ScratchDir dir;
  Arrays arrays = ModelArrays(20);
  arrays["kintree_table"].values[0] = -1;
  const BodyModelData stored = LoadSmplxModel(WriteModel(dir, ModelArrays(20)), TestOptions());
  const BodyModelData deflated = LoadSmplxModel(WriteModel(dir, arrays, "z.npz", true), TestOptions());
  EXPECT_EQ(stored.vertex_template, deflated.vertex_template);
  EXPECT_EQ(stored.pose_dirs, deflated.pose_dirs);
  EXPECT_EQ(stored.shape_dirs, deflated.shape_dirs);
}

TEST(SmplxFileTest, V11FilesTakeTheFirstShapeAndExpressionColumns) {
  ScratchDir dir;
  const BodyModelData d = LoadSmplxModel(WriteModel(dir, ModelArrays(400)), TestOptions());
  for (int v : {3, 111}) {
    for (int a = 0; a < 3; ++a) {
      for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(d.shape_dirs(3 * v + a, i), S(v, a, i));
        EXPECT_EQ(d.expression_dirs(3 * v + a, i), S(v, a, 300 + i));
      }
    }
  }
}

TEST(SmplxFileTest, ShapeAndExpressionMoveTemplateAndJoints) {
  for (const int width : {20, 400}) {
    ScratchDir dir;
    const BodyModel model = LoadSmplxBodyModel(WriteModel(dir, ModelArrays(width)), TestOptions());
    const int e = width == 20 ? 10 : 300;
    BodyModelParams params;
    params.betas(2) = 1.5;
    params.expression(1) = -0.5;
    const PosedBody body = model.Pose(params);
    for (int v = 0; v < kV; ++v) {
      const Eigen::Vector3d dir_shape(S(v, 0, 2), S(v, 1, 2), S(v, 2, 2));
      const Eigen::Vector3d dir_expr(S(v, 0, e + 1), S(v, 1, e + 1), S(v, 2, e + 1));
      ExpectNear(body.vertices.col(v), TemplateVertex(v) + 1.5 * dir_shape - 0.5 * dir_expr, "vertex");
    }
    const Eigen::Matrix3Xd rest = model.RestJoints(params);
    for (int j = 0; j < kJ; ++j) {
      const Eigen::Vector3d mean = 0.5 * (body.vertices.col(2 * j) + body.vertices.col(2 * j + 1));
      ExpectNear(rest.col(j), mean, "rest joint");  // J_regressor applied to the shaped mesh
      ExpectNear(body.joints.col(j), mean, "posed joint");
    }
  }
}

TEST(SmplxFileTest, RotatedJointRotatesItsVerticesAndAddsPoseCorrectives) {
  ScratchDir dir;
  const std::string path = WriteModel(dir, ModelArrays(20));
  const BodyModel model = LoadSmplxBodyModel(path, TestOptions());
  BodyModelParams params;
  const int elbow = smplx::kLeftElbow, wrist = smplx::kLeftWrist;
  params.pose.col(elbow) = Eigen::Vector3d(0, 0, kPi / 2);
  params.transl = Eigen::Vector3d(0.1, -0.2, 0.3);
  const PosedBody body = model.Pose(params);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t = params.transl;
  const Eigen::Vector3d c_e = JointCenter(elbow), c_w = JointCenter(wrist);
  // Rz(90) maps (x, y, z) to (-y, x, z).
  const Eigen::Vector3d h = HalfSpan(elbow);
  ExpectNear(body.vertices.col(2 * elbow), c_e + Eigen::Vector3d(-h.y(), h.x(), h.z()) + t, "elbow vertex");
  ExpectNear(body.vertices.col(2 * elbow + 1), c_e - Eigen::Vector3d(-h.y(), h.x(), h.z()) + t, "elbow vertex");
  ExpectNear(body.joints.col(elbow), c_e + t, "elbow");
  ExpectNear(body.joints.col(wrist), c_e + R * (c_w - c_e) + t, "wrist");
  ExpectNear(body.vertices.col(2 * wrist), c_e + R * (c_w - c_e) + R * HalfSpan(wrist) + t, "wrist vertex");
  ExpectNear(body.vertices.col(115), c_e + R * (TemplateVertex(115) - c_e) + t, "blended vertex");
  ExpectNear(body.vertices.col(2 * smplx::kRightElbow), TemplateVertex(2 * smplx::kRightElbow) + t, "other arm");
  // Pelvis vertices gain posedirs * (R - I) of the elbow (block 9 (elbow - 1)).
  const Eigen::Matrix3d D = R - Eigen::Matrix3d::Identity();
  for (int v : {118, 119}) {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) offset(a) += P(v, a, 9 * (elbow - 1) + 3 * r + c) * D(r, c);
      }
    }
    EXPECT_GT(offset.norm(), 1e-4);
    ExpectNear(body.vertices.col(v), TemplateVertex(v) + offset + t, "corrected vertex");
  }
  SmplxFileOptions lean = TestOptions();
  lean.load_pose_correctives = false;
  ExpectNear(LoadSmplxBodyModel(path, lean).Pose(params).vertices.col(119), TemplateVertex(119) + t, "no corrective");
}

TEST(SmplxFileTest, KeypointsFollowOpenPoseAndIbugOrders) {
  ScratchDir dir;
  const std::string path = WriteModel(dir, ModelArrays(20));
  SmplxFileOptions options = TestOptions();
  options.load_pose_correctives = false;  // Points() has no correctives; compare like with like
  const BodyModel model = LoadSmplxBodyModel(path, options);
  const ModelKeypoints& k = model.keypoints();
  ASSERT_EQ(k.body25.size(), 25u);
  ASSERT_EQ(k.left_hand.size(), 21u);
  ASSERT_EQ(k.right_hand.size(), 21u);
  ASSERT_EQ(k.face68.size(), 68u);
  const std::vector<int> body_joints = {-1, smplx::kNeck, smplx::kRightShoulder, smplx::kRightElbow,
                                        smplx::kRightWrist, smplx::kLeftShoulder, smplx::kLeftElbow,
                                        smplx::kLeftWrist, smplx::kPelvis, smplx::kRightHip, smplx::kRightKnee,
                                        smplx::kRightAnkle, smplx::kLeftHip, smplx::kLeftKnee, smplx::kLeftAnkle};
  for (int i = 0; i < 25; ++i) EXPECT_EQ(k.body25[i].joint, i < 15 ? body_joints[i] : -1) << i;
  const std::vector<int> body_vertices = {111, 112, 113, 114, 2 * smplx::kLeftFoot, 2 * smplx::kLeftFoot + 1,
                                          2 * smplx::kLeftAnkle, 2 * smplx::kRightFoot, 2 * smplx::kRightFoot + 1,
                                          2 * smplx::kRightAnkle};
  EXPECT_EQ(k.body25[0].vertices[0].first, 110);
  for (int i = 15; i < 25; ++i) EXPECT_EQ(k.body25[i].vertices[0].first, body_vertices[i - 15]) << i;
  const std::vector<int> hand = {smplx::kLeftWrist,   smplx::kLeftThumb1,  smplx::kLeftThumb2, smplx::kLeftThumb3, -1,
                                 smplx::kLeftIndex1,  smplx::kLeftIndex2,  smplx::kLeftIndex3, -1,
                                 smplx::kLeftMiddle1, smplx::kLeftMiddle2, smplx::kLeftMiddle3, -1,
                                 smplx::kLeftRing1,   smplx::kLeftRing2,   smplx::kLeftRing3,  -1,
                                 smplx::kLeftPinky1,  smplx::kLeftPinky2,  smplx::kLeftPinky3, -1};
  for (int i = 0; i < 21; ++i) {
    EXPECT_EQ(k.left_hand[i].joint, hand[i]) << i;
    const int right = i == 0 ? smplx::kRightWrist : hand[i] - smplx::kLeftHandFirstJoint + smplx::kRightHandFirstJoint;
    EXPECT_EQ(k.right_hand[i].joint, hand[i] < 0 ? -1 : right) << i;
  }
  EXPECT_EQ(k.left_hand[4].vertices[0].first, 2 * smplx::kLeftThumb3);
  EXPECT_EQ(k.left_hand[20].vertices[0].first, 2 * smplx::kLeftPinky3);
  EXPECT_EQ(k.right_hand[12].vertices[0].first, 2 * smplx::kRightMiddle3);

  BodyModelParams params;
  params.pose.col(smplx::kNeck) = Eigen::Vector3d(0.3, -0.2, 0.1);
  params.pose.col(smplx::kHead) = Eigen::Vector3d(0, 0.4, 0);
  params.pose.col(smplx::kLeftElbow) = Eigen::Vector3d(0, 0, 1.0);
  params.pose.col(0) = Eigen::Vector3d(0.1, 0.2, 0.3);
  params.transl = Eigen::Vector3d(1, 2, 3);
  params.betas(0) = 0.7;
  const PosedBody body = model.Pose(params);
  auto bary = [&](int face, const Eigen::Vector3d& b) {
    return Eigen::Vector3d(b(0) * body.vertices.col(Face(face, 0)) + b(1) * body.vertices.col(Face(face, 1)) +
                           b(2) * body.vertices.col(Face(face, 2)));
  };
  const Eigen::Matrix3Xd face = model.Points(params, k.face68);
  for (int i = 0; i < 17; ++i) ExpectNear(face.col(i), bary(ContourFace(0, i), ContourBary(0)), "contour");
  for (int i = 0; i < 51; ++i) ExpectNear(face.col(17 + i), bary(LandmarkFace(i), LandmarkBary(i)), "landmark");
  const Eigen::Matrix3Xd body25 = model.Points(params, k.body25);
  ExpectNear(body25.col(1), body.joints.col(smplx::kNeck), "Neck");
  ExpectNear(body25.col(8), body.joints.col(smplx::kPelvis), "MidHip");
  ExpectNear(body25.col(0), body.vertices.col(110), "Nose");
  const Eigen::Matrix3Xd left = model.Points(params, k.left_hand);
  ExpectNear(left.col(0), body.joints.col(smplx::kLeftWrist), "wrist");
  ExpectNear(left.col(8), body.vertices.col(2 * smplx::kLeftIndex3), "index tip");

  options.contour_yaw_bin = 39;
  const BodyModelData turned = LoadSmplxModel(path, options);
  const auto& p = turned.keypoints.face68[3].vertices;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].first, Face(ContourFace(39, 3), 0));
  EXPECT_DOUBLE_EQ(p[1].second, ContourBary(39)(1));
}

// ---- Errors: each names the file and the key.

TEST(SmplxFileTest, ReportsMissingTruncatedAndPickleFiles) {
  ScratchDir dir;
  EXPECT_IO_ERROR(LoadSmplxModel(dir.Path("none.npz")), AllOf(HasSubstr(dir.Path("none.npz")), HasSubstr("no such file")));
  const std::string pkl = dir.Path("SMPLX_NEUTRAL.pkl");
  EXPECT_IO_ERROR(LoadSmplxModel(pkl), AllOf(HasSubstr(pkl), HasSubstr("Python pickles"), HasSubstr("np.savez")));
  const std::string full = ModelWriter(ModelArrays(20)).Bytes({});
  const std::string cut = dir.Write("cut.npz", full.substr(0, full.size() / 2));
  EXPECT_IO_ERROR(LoadSmplxModel(cut, TestOptions()), AllOf(HasSubstr(cut), HasSubstr("truncated")));
}

TEST(SmplxFileTest, ReportsMissingKeysWrongShapesAndDtypes) {
  ScratchDir dir;
  Arrays arrays = ModelArrays(20);
  arrays.erase("weights");
  std::string path = WriteModel(dir, arrays, "a.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), HasSubstr(path + ": key 'weights': missing"));

  arrays = ModelArrays(20);
  arrays["v_template"] = Array{"<f8", {kV, 2}, std::vector<double>(2 * kV, 0.0)};
  path = WriteModel(dir, arrays, "b.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()),
                  HasSubstr(path + ": key 'v_template': has shape (120, 2), expected (V, 3)"));

  arrays = ModelArrays(20);
  arrays["weights"] = Array{"<f8", {kV, 54}, std::vector<double>(54 * kV, 0.0)};
  path = WriteModel(dir, arrays, "c.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()),
                  HasSubstr(path + ": key 'weights': has shape (120, 54), expected (V, 55) = (120, 55)"));

  arrays = ModelArrays(20);
  arrays["posedirs"] = Array{"<f8", {kV, 3, 207}, std::vector<double>(kV * 3 * 207, 0.0)};
  path = WriteModel(dir, arrays, "d.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), AllOf(HasSubstr(path + ": key 'posedirs'"), HasSubstr("SMPL has 207")));

  arrays = ModelArrays(20);
  const Array shapedirs = arrays["shapedirs"];
  arrays.erase("shapedirs");
  NpzWriter writer = ModelWriter(arrays);
  writer.AddRaw("shapedirs.npy", testing_npz::NpyHeaderBytes(">f8", shapedirs.shape, false) +
                                     std::string(8 * shapedirs.values.size(), '\0'));
  path = dir.Path("e.npz");
  writer.Write(path, {});
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), HasSubstr(path + ": entry 'shapedirs.npy': unsupported dtype '>f8'"));

  arrays = ModelArrays(20);
  arrays["v_template"].values[7] = std::nan("");
  path = WriteModel(dir, arrays, "f.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), HasSubstr(path + ": key 'v_template': has non-finite values"));
}

TEST(SmplxFileTest, ReportsOtherModelsAndUnknownShapeWidths) {
  ScratchDir dir;
  std::string path = WriteModel(dir, ModelArrays(15), "a.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), AllOf(HasSubstr(path + ": key 'shapedirs': has 15 directions"),
                                                             HasSubstr("v1.0 files have 20"), HasSubstr("400")));
  Arrays arrays = ModelArrays(20);
  arrays["kintree_table"] = Array{"<i8", {2, 24}, std::vector<double>(48, 0.0)};
  path = WriteModel(dir, arrays, "b.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()),
                  AllOf(HasSubstr(path + ": key 'kintree_table': has 24 joints"), HasSubstr("SMPL model")));

  arrays = ModelArrays(20);
  arrays["J_regressor"] = Array{"<f8", {52, kV}, std::vector<double>(52 * kV, 0.0)};
  path = WriteModel(dir, arrays, "c.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()),
                  AllOf(HasSubstr(path + ": key 'J_regressor': has 52 rows"), HasSubstr("SMPL-H model")));

  arrays = ModelArrays(20);
  arrays["kintree_table"].values[12] = 6;
  path = WriteModel(dir, arrays, "d.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()),
                  HasSubstr(path + ": key 'kintree_table': joint 12 (neck) has parent 6, SMPL-X has 9"));
}

TEST(SmplxFileTest, ReportsBadIndicesOptionsAndWeights) {
  ScratchDir dir;
  const std::string good = WriteModel(dir, ModelArrays(20), "good.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(good), AllOf(HasSubstr(good), HasSubstr("keypoint_vertices.nose = 9120"),
                                              HasSubstr("120 vertices")));
  SmplxFileOptions options = TestOptions();
  options.contour_yaw_bin = 79;
  EXPECT_IO_ERROR(LoadSmplxModel(good, options), AllOf(HasSubstr(good), HasSubstr("contour_yaw_bin = 79")));

  Arrays arrays = ModelArrays(20);
  arrays["f"].values[4] = kV;
  std::string path = WriteModel(dir, arrays, "a.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), HasSubstr(path + ": key 'f': value 120"));

  arrays = ModelArrays(20);
  arrays["lmk_faces_idx"].values[50] = kF;
  path = WriteModel(dir, arrays, "b.npz");
  EXPECT_IO_ERROR(LoadSmplxModel(path, TestOptions()), HasSubstr(path + ": key 'lmk_faces_idx': value 50"));

  arrays = ModelArrays(20);
  arrays["weights"].values[0] = 0.5;  // vertex 0 weights sum to 0.5
  path = WriteModel(dir, arrays, "c.npz");
  EXPECT_NO_THROW(LoadSmplxModel(path, TestOptions()));
  EXPECT_IO_ERROR(LoadSmplxBodyModel(path, TestOptions()), AllOf(HasSubstr(path + ": "), HasSubstr("skin")));
}

}  // namespace
}  // namespace tcap
