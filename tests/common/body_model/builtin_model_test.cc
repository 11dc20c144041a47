// Tests of the built-in body model: its data validates, its rest body has a person's
// proportions and keypoints, each beta and expression coefficient does what builtin_model.h
// says, forward kinematics gives known answers and the analytic Jacobians match finite
// differences. The mesh has its own tests (builtin_mesh_test.cc).

#include "common/body_model/builtin_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/body_model/model_point_evaluator.h"

namespace tcap {
namespace {

using Eigen::Vector3d;

const BodyModel& Model() { return BuiltinBodyModel(); }
int MeshCount() { return BuiltinMarkerBegin(); }

// BODY_25 indices.
enum Body25 {
  kNose = 0, kNeck25, kRShoulder, kRElbow, kRWrist, kLShoulder, kLElbow, kLWrist, kMidHip, kRHip, kRKnee, kRAnkle,
  kLHip, kLKnee, kLAnkle, kREye, kLEye, kREar, kLEar, kLBigToe, kLSmallToe, kLHeel, kRBigToe, kRSmallToe, kRHeel,
};

BodyModelParams WithBeta(int i, double value) {
  BodyModelParams p;
  p.betas(i) = value;
  return p;
}

Eigen::Matrix3Xd Body25(const BodyModelParams& p) { return Model().Points(p, Model().keypoints().body25); }
Eigen::Matrix3Xd Face(const BodyModelParams& p) { return Model().Points(p, Model().keypoints().face68); }
Eigen::Matrix3Xd LeftHand(const BodyModelParams& p) { return Model().Points(p, Model().keypoints().left_hand); }

/// The mesh part of the posed vertices.
Eigen::Matrix3Xd Mesh(const BodyModelParams& p) { return Model().Pose(p).vertices.leftCols(MeshCount()); }

double Stature(const BodyModelParams& p) {
  const Eigen::Matrix3Xd v = Mesh(p);
  return v.row(1).maxCoeff() - v.row(1).minCoeff();
}

double Distance(const Eigen::Matrix3Xd& m, int a, int b) { return (m.col(a) - m.col(b)).norm(); }

BodyModelParams RandomParams(std::mt19937* rng) {
  std::normal_distribution<double> pose(0.0, 0.35);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0), transl(-1.0, 1.0);
  BodyModelParams p;
  for (int j = 0; j < smplx::kJointCount; ++j) p.pose.col(j) = Vector3d(pose(*rng), pose(*rng), pose(*rng));
  p.transl = Vector3d(transl(*rng), transl(*rng), transl(*rng));
  for (int i = 0; i < smplx::kShapeCount; ++i) p.betas(i) = coefficient(*rng);
  for (int i = 0; i < smplx::kExpressionCount; ++i) p.expression(i) = 0.5 * coefficient(*rng);
  return p;
}

TEST(BuiltinModel, DataValidatesAndHasTheDocumentedLayout) {
  const BodyModelData data = MakeBuiltinBodyModelData();
  EXPECT_NO_THROW(BodyModel{data});
  const BodyModel& m = Model();
  EXPECT_EQ(m.name(), "builtin");
  EXPECT_EQ(&m, &BuiltinBodyModel());
  EXPECT_EQ(m.vertex_count(), MeshCount() + builtin::kMarkerCount);
  EXPECT_GE(MeshCount(), 1500);
  EXPECT_LE(MeshCount(), 3000);
  EXPECT_EQ(m.data().pose_dirs.size(), 0);
  EXPECT_EQ(m.keypoints().body25.size(), 25u);
  EXPECT_EQ(m.keypoints().left_hand.size(), 21u);
  EXPECT_EQ(m.keypoints().right_hand.size(), 21u);
  EXPECT_EQ(m.keypoints().face68.size(), 68u);
  // Deterministic.
  EXPECT_TRUE(data.vertex_template.isApprox(m.data().vertex_template, 0.0));
  EXPECT_TRUE(data.shape_dirs.isApprox(m.data().shape_dirs, 0.0));
  // At most 4 influences per vertex; joint keypoints where the joints exist.
  for (const auto& skin : m.data().skin) EXPECT_LE(skin.size(), 4u);
  const auto& b = m.keypoints().body25;
  EXPECT_EQ(b[kNeck25].joint, smplx::kNeck);
  EXPECT_EQ(b[kMidHip].joint, smplx::kPelvis);
  EXPECT_EQ(b[kLWrist].joint, smplx::kLeftWrist);
  EXPECT_EQ(b[kRAnkle].joint, smplx::kRightAnkle);
  EXPECT_EQ(b[kNose].joint, -1);
  EXPECT_EQ(b[kNose].vertices, m.keypoints().face68[30].vertices);
  EXPECT_EQ(m.keypoints().left_hand[1].joint, smplx::kLeftThumb1);
  EXPECT_EQ(m.keypoints().left_hand[5].joint, smplx::kLeftIndex1);
  EXPECT_EQ(m.keypoints().right_hand[19].joint, smplx::kRightPinky3);
  EXPECT_EQ(m.keypoints().right_hand[15].joint, smplx::kRightRing3);
  EXPECT_EQ(m.keypoints().left_hand[4].vertices[0].first, MeshCount() + builtin::kFingertipMarker);
}

TEST(BuiltinModel, RestBodyStandsOnTheFloorAtTheMeanStature) {
  const BodyModelParams rest;
  const Eigen::Matrix3Xd v = Mesh(rest);
  EXPECT_NEAR(v.row(1).maxCoeff(), builtin::kMeanStature, 0.01);
  EXPECT_NEAR(v.row(1).minCoeff(), 0.0, 0.003);
  const Eigen::Matrix3Xd k = Body25(rest);
  for (int i : {kLHeel, kRHeel, kLBigToe, kRBigToe, kLSmallToe, kRSmallToe}) EXPECT_NEAR(k(1, i), 0.009, 0.005);
  // Winter's proportions at 1.75 m.
  EXPECT_NEAR(k(1, kMidHip), 0.530 * 1.75, 1e-9);
  EXPECT_NEAR(k(1, kLShoulder), 0.818 * 1.75, 1e-9);
  EXPECT_NEAR(Distance(k, kLShoulder, kRShoulder), 0.259 * 1.75, 1e-9);
  EXPECT_NEAR(Distance(k, kLShoulder, kLElbow), 0.186 * 1.75, 1e-9);
  EXPECT_NEAR(Distance(k, kRElbow, kRWrist), 0.146 * 1.75, 1e-9);
  EXPECT_NEAR(k(1, kLKnee), 0.285 * 1.75, 1e-9);
  EXPECT_NEAR(k(1, kRAnkle), 0.039 * 1.75, 1e-9);
  EXPECT_NEAR(k(1, kLEye), 0.936 * 1.75, 1e-9);
  EXPECT_NEAR(Distance(k, kLEye, kREye), 0.063, 0.002);
  EXPECT_NEAR(Face(rest)(1, 8), 0.870 * 1.75, 0.003);  // chin
}

TEST(BuiltinModel, Body25KeypointsAreWhereAPersonsAre) {
  const Eigen::Matrix3Xd k = Body25(BodyModelParams{});
  const PosedBody posed = Model().Pose(BodyModelParams{}, false);
  const Vector3d head = posed.joints.col(smplx::kHead);
  EXPECT_GT(k(2, kNose), head.z() + 0.08);  // the nose is in front of the head
  // The jaw joint lies in front of and below the ears; the eye joints behind the pupils.
  const Vector3d jaw = posed.joints.col(smplx::kJaw);
  EXPECT_GT(jaw.z(), k(2, kLEar));
  EXPECT_LT(jaw.y(), k(1, kLEar));
  EXPECT_NEAR(jaw.x(), 0.0, 1e-12);
  EXPECT_LT(posed.joints(2, smplx::kLeftEye), k(2, kLEye));
  EXPECT_NEAR(posed.joints(0, smplx::kLeftEye), k(0, kLEye), 1e-12);
  EXPECT_GT(posed.joints(0, smplx::kLeftEye), 0.0);
  EXPECT_GT(k(2, kNose), k(2, kLEye));
  EXPECT_GT(k(2, kLEye), k(2, kLEar) + 0.05);
  EXPECT_GT(k(1, kLEye), k(1, kNose));
  EXPECT_GT(k(1, kNose), k(1, kNeck25) + 0.1);
  for (int l : {kLShoulder, kLElbow, kLWrist, kLHip, kLKnee, kLAnkle, kLEye, kLEar, kLBigToe, kLSmallToe, kLHeel}) {
    EXPECT_GT(k(0, l), 0.02) << "left keypoint " << l;
  }
  for (int r : {kRShoulder, kRElbow, kRWrist, kRHip, kRKnee, kRAnkle, kREye, kREar, kRBigToe, kRSmallToe, kRHeel}) {
    EXPECT_LT(k(0, r), -0.02) << "right keypoint " << r;
  }
  for (int c : {kNose, kNeck25, kMidHip}) EXPECT_NEAR(k(0, c), 0.0, 1e-9);
  EXPECT_GT(k(2, kLBigToe), k(2, kLHeel) + 0.2);
  EXPECT_GT(k(2, kRSmallToe), k(2, kRHeel) + 0.15);
  EXPECT_GT(k(2, kLBigToe), k(2, kLSmallToe));
  EXPECT_LT(std::abs(k(0, kLBigToe)), std::abs(k(0, kLSmallToe)));  // big toe medial
  EXPECT_NEAR(Distance(k, kLHip, kRHip), 0.7 * 0.191 * 1.75, 1e-9);
  // Left hand: fingers along +x, the thumb forward, the index on the thumb side.
  const Eigen::Matrix3Xd h = LeftHand(BodyModelParams{});
  EXPECT_GT(h(0, 12), h(0, 0) + 0.17);  // middle tip
  EXPECT_GT(h(2, 4), h(2, 8));          // thumb tip in front of the index tip
  EXPECT_GT(h(2, 8), h(2, 20) + 0.03);  // index in front of the pinky
  EXPECT_NEAR(Distance(h, 0, 12), 0.108 * 1.75, 0.01);
}

TEST(BuiltinModel, FaceLandmarksAreASchematicAdultFace) {
  const Eigen::Matrix3Xd f = Face(BodyModelParams{});
  // iBUG: point 0 on the person's right (-x), 16 on the left; eyes and brows likewise.
  EXPECT_LT(f(0, 0), -0.05);
  EXPECT_GT(f(0, 16), 0.05);
  EXPECT_LT(f(0, 36), f(0, 39));
  EXPECT_LT(f(0, 39), 0.0);
  EXPECT_GT(f(0, 42), 0.0);
  EXPECT_LT(f(0, 42), f(0, 45));
  EXPECT_LT(f(0, 17), f(0, 21));
  EXPECT_LT(f(0, 48), f(0, 54));
  // Inter-ocular (eye centres) ~6.3 cm, outer corners ~9 cm, mouth ~5 cm.
  const Vector3d right_eye = f.middleCols(36, 6).rowwise().mean(), left_eye = f.middleCols(42, 6).rowwise().mean();
  EXPECT_NEAR((left_eye - right_eye).norm(), 0.063, 0.004);
  EXPECT_NEAR(Distance(f, 36, 45), 0.09, 0.006);
  EXPECT_NEAR(Distance(f, 48, 54), 0.05, 0.005);
  // Vertical order: brows > eyes > nose tip > mouth > chin.
  EXPECT_GT(f(1, 19), f(1, 37));
  EXPECT_GT(f(1, 37), f(1, 30));
  EXPECT_GT(f(1, 30), f(1, 51));
  EXPECT_GT(f(1, 51), f(1, 57));
  EXPECT_GT(f(1, 57), f(1, 8));
  EXPECT_GT(f(2, 30), f(2, 27));  // the nose tip sticks out
  for (int i = 0; i < 16; ++i) EXPECT_LT(f(0, i), f(0, i + 1)) << "jaw contour " << i;
}

TEST(BuiltinModel, StatureBetaScalesTheBodyMonotonically) {
  double previous = 0.0;
  for (double b = -3.0; b <= 3.0; b += 1.0) {
    const double stature = Stature(WithBeta(0, b));
    EXPECT_NEAR(stature, 1.75 + 0.04 * b, 0.012) << "beta0 " << b;
    if (b > -3.0) {
      EXPECT_GT(stature, previous + 0.035);
    }
    previous = stature;
    EXPECT_NEAR(Mesh(WithBeta(0, b)).row(1).minCoeff(), 0.0, 0.003);  // still on the floor
  }
}

TEST(BuiltinModel, EachBetaChangesWhatItClaims) {
  const BodyModelParams rest;
  const Eigen::Matrix3Xd k0 = Body25(rest);
  const auto joints = [](const BodyModelParams& p) { return Model().RestJoints(p); };
  const Eigen::Matrix3Xd j0 = joints(rest);
  for (double b : {-3.0, 3.0}) {
    SCOPED_TRACE(b);
    // beta1: leg length from the trunk, stature unchanged.
    const Eigen::Matrix3Xd legs = Body25(WithBeta(1, b));
    EXPECT_NEAR(legs(1, kMidHip) - k0(1, kMidHip), 0.015 * b, 1e-6);
    EXPECT_NEAR(legs(1, kNeck25), k0(1, kNeck25), 1e-9);
    EXPECT_NEAR(Stature(WithBeta(1, b)), Stature(rest), 1e-6);
    // beta2, beta3: breadths.
    EXPECT_NEAR(Distance(Body25(WithBeta(2, b)), kLShoulder, kRShoulder) - Distance(k0, kLShoulder, kRShoulder),
                0.02 * b, 1e-6);
    EXPECT_NEAR(Distance(Body25(WithBeta(3, b)), kLHip, kRHip) - Distance(k0, kLHip, kRHip), 0.016 * b, 1e-6);
    // beta4: arm length.
    const Eigen::Matrix3Xd arms = Body25(WithBeta(4, b));
    EXPECT_NEAR(Distance(arms, kLShoulder, kLWrist) / Distance(k0, kLShoulder, kLWrist), 1.0 + 0.03 * b, 1e-6);
    // beta5: girth changes the mesh only.
    EXPECT_TRUE(joints(WithBeta(5, b)).isApprox(j0, 1e-12));
    const Eigen::Matrix3Xd girth = Mesh(WithBeta(5, b)), mesh0 = Mesh(rest);
    const auto trunk_depth = [](const Eigen::Matrix3Xd& v) {
      double depth = 0.0;
      for (int i = 0; i < v.cols(); ++i) {
        if (std::abs(v(0, i)) < 0.05 && std::abs(v(1, i) - 1.2) < 0.05) depth = std::max(depth, v(2, i));
      }
      return depth;
    };
    EXPECT_GT(b * (trunk_depth(girth) - trunk_depth(mesh0)), 0.01);
    // beta6: head size (ears apart, eyes apart), about the head joint.
    const Eigen::Matrix3Xd head = Body25(WithBeta(6, b));
    EXPECT_NEAR(Distance(head, kLEar, kREar) / Distance(k0, kLEar, kREar), 1.0 + 0.04 * b, 1e-6);
    EXPECT_TRUE(joints(WithBeta(6, b)).col(smplx::kHead).isApprox(j0.col(smplx::kHead), 1e-12));
    // beta7: hand size.
    const Eigen::Matrix3Xd hand = LeftHand(WithBeta(7, b)), hand0 = LeftHand(rest);
    EXPECT_NEAR(Distance(hand, 0, 12) / Distance(hand0, 0, 12), 1.0 + 0.05 * b, 1e-6);
    // beta8: neck length.
    const Eigen::Matrix3Xd neck = joints(WithBeta(8, b));
    EXPECT_NEAR(neck(1, smplx::kHead) - j0(1, smplx::kHead), 0.01 * b, 1e-9);
    EXPECT_NEAR(neck(1, smplx::kNeck), j0(1, smplx::kNeck), 1e-12);
    // beta9: foot length.
    const Eigen::Matrix3Xd foot = Body25(WithBeta(9, b));
    EXPECT_NEAR(Distance(foot, kLHeel, kLBigToe) / Distance(k0, kLHeel, kLBigToe), 1.0 + 0.05 * b, 0.01);
  }
  // Betas other than stature, neck and head leave the stature alone (within the mesh's
  // coarseness); all keep the soles on the floor.
  for (int i = 1; i < smplx::kShapeCount; ++i) {
    EXPECT_NEAR(Mesh(WithBeta(i, 3.0)).row(1).minCoeff(), 0.0, 0.003) << "beta" << i;
    if (i != 6 && i != 8) {
      EXPECT_NEAR(Stature(WithBeta(i, 3.0)), Stature(rest), 1e-6) << "beta" << i;
    }
  }
  EXPECT_GT(Stature(WithBeta(6, 3.0)), Stature(rest) + 0.01);
  EXPECT_NEAR(Stature(WithBeta(8, 3.0)), Stature(rest) + 0.03, 1e-6);
}

TEST(BuiltinModel, ForwardKinematicsKnownAnswers) {
  const double forearm = 0.146 * 1.75;
  BodyModelParams p;
  p.pose.col(smplx::kLeftElbow) = Vector3d(0.0, -0.5 * std::numbers::pi, 0.0);
  const PosedBody bent = Model().Pose(p, false);
  const Vector3d elbow = bent.joints.col(smplx::kLeftElbow);
  EXPECT_TRUE((bent.joints.col(smplx::kLeftWrist) - elbow).isApprox(Vector3d(0.0, 0.0, forearm), 1e-9));
  // The right elbow bends forward with +90 deg about y.
  p.pose.col(smplx::kRightElbow) = Vector3d(0.0, 0.5 * std::numbers::pi, 0.0);
  const PosedBody both = Model().Pose(p, false);
  EXPECT_NEAR(both.joints(2, smplx::kRightWrist) - both.joints(2, smplx::kRightElbow), forearm, 1e-9);
  // Knee flexion (+x) moves the ankle backward and up.
  BodyModelParams knee;
  knee.pose.col(smplx::kLeftKnee) = Vector3d(0.5, 0.0, 0.0);
  const PosedBody flexed = Model().Pose(knee, false), straight = Model().Pose(BodyModelParams{}, false);
  EXPECT_LT(flexed.joints(2, smplx::kLeftAnkle), straight.joints(2, smplx::kLeftAnkle) - 0.1);
  EXPECT_GT(flexed.joints(1, smplx::kLeftAnkle), straight.joints(1, smplx::kLeftAnkle));
  // Global orientation turns about the pelvis; translation adds.
  BodyModelParams turned;
  turned.pose.col(0) = Vector3d(0.0, std::numbers::pi, 0.0);
  turned.transl = Vector3d(1.0, 0.0, 2.0);
  const Eigen::Matrix3Xd k = Body25(turned), k0 = Body25(BodyModelParams{});
  EXPECT_NEAR(k(0, kLShoulder) - 1.0, -k0(0, kLShoulder), 1e-9);
  EXPECT_NEAR(k(2, kNose) - 2.0, -k0(2, kNose), 1e-9);
  EXPECT_TRUE(k.col(kMidHip).isApprox(k0.col(kMidHip) + turned.transl, 1e-12));
}

TEST(BuiltinModel, HandMeansCurlTheFingersTowardThePalm) {
  const BodyModelData& d = Model().data();
  BodyModelParams p;
  p.SetJoints(smplx::kLeftHandFirstJoint, d.left_hand_mean);
  p.SetJoints(smplx::kRightHandFirstJoint, d.right_hand_mean);
  const Eigen::Matrix3Xd left = Model().Points(p, Model().keypoints().left_hand);
  const Eigen::Matrix3Xd right = Model().Points(p, Model().keypoints().right_hand);
  const Eigen::Matrix3Xd left0 = LeftHand(BodyModelParams{});
  for (int tip : {8, 12, 16, 20}) {
    EXPECT_LT(left(1, tip), left(1, 0) - 0.01) << tip;   // below the wrist: toward the palm (-y)
    EXPECT_LT(right(1, tip), right(1, 0) - 0.01) << tip;
    EXPECT_LT(left(0, tip), left0(0, tip));              // and pulled back toward the wrist
  }
  EXPECT_LT(d.left_hand_mean(2), 0.0);   // index1 flexion about -z on the left
  EXPECT_GT(d.right_hand_mean(2), 0.0);  // and +z on the right
}

// The analytic Jacobian of every keypoint set and of some mesh vertices matches central
// differences on random poses, shapes and expressions.
TEST(BuiltinModel, AnalyticJacobiansMatchFiniteDifferences) {
  const ModelKeypoints& kp = Model().keypoints();
  std::vector<ModelPoint> mesh_points;
  for (int v = 0; v < MeshCount(); v += 61) mesh_points.push_back(ModelPoint::Vertex(v));
  mesh_points.push_back(ModelPoint{-1, {{3, 0.2}, {500, 0.5}, {1200, 0.3}}});
  const std::vector<std::pair<std::string, std::vector<ModelPoint>>> sets = {
      {"body25", kp.body25}, {"left_hand", kp.left_hand}, {"right_hand", kp.right_hand}, {"face68", kp.face68},
      {"mesh", mesh_points}};
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const BodyModelParams params = RandomParams(&rng);
    const auto x = params.ToVector();
    for (const auto& [name, points] : sets) {
      SCOPED_TRACE(name);
      ModelPointEvaluator evaluator(Model(), points);
      Eigen::Matrix3Xd positions;
      ModelPointEvaluator::Jacobian jacobian;
      evaluator.Evaluate(x.data(), &positions, &jacobian);
      EXPECT_TRUE(positions.isApprox(Model().Points(params, points), 1e-12));
      const double h = 1e-6;
      double worst = 0.0;
      for (int c = 0; c < smplx::kParamCount; ++c) {
        auto plus = x, minus = x;
        plus(c) += h;
        minus(c) -= h;
        Eigen::Matrix3Xd p_plus, p_minus;
        evaluator.Evaluate(plus.data(), &p_plus, nullptr);
        evaluator.Evaluate(minus.data(), &p_minus, nullptr);
        const Eigen::VectorXd numeric =
            Eigen::Map<const Eigen::VectorXd>(Eigen::Matrix3Xd((p_plus - p_minus) / (2 * h)).data(), 3 * points.size());
        const Eigen::VectorXd analytic = jacobian.col(c);
        worst = std::max(worst, (numeric - analytic).cwiseAbs().maxCoeff() / std::max(1.0, analytic.cwiseAbs().maxCoeff()));
      }
      EXPECT_LT(worst, 1e-6);
    }
  }
}

TEST(BuiltinModel, PointsEqualThePosedMesh) {
  std::mt19937 rng(11);
  const BodyModelParams params = RandomParams(&rng);
  const PosedBody posed = Model().Pose(params);
  std::vector<ModelPoint> markers;
  for (int v = MeshCount(); v < Model().vertex_count(); ++v) markers.push_back(ModelPoint::Vertex(v));
  for (int v = 0; v < MeshCount(); v += 97) markers.push_back(ModelPoint::Vertex(v));
  const Eigen::Matrix3Xd points = Model().Points(params, markers);
  for (size_t i = 0; i < markers.size(); ++i) {
    EXPECT_LT((points.col(i) - posed.vertices.col(markers[i].vertices[0].first)).norm(), 1e-12) << i;
  }
  std::vector<ModelPoint> joints;
  for (int j = 0; j < smplx::kJointCount; ++j) joints.push_back(ModelPoint::Joint(j));
  EXPECT_TRUE(Model().Points(params, joints).isApprox(posed.joints, 1e-12));
}

TEST(BuiltinModel, JawAndExpressionMoveOnlyTheFace) {
  const BodyModelParams rest;
  const Eigen::Matrix3Xd f0 = Face(rest), b0 = Body25(rest), h0 = LeftHand(rest);
  BodyModelParams open;
  open.pose.col(smplx::kJaw) = Vector3d(0.3, 0.0, 0.0);
  const Eigen::Matrix3Xd f = Face(open);
  for (int i : {8, 57, 66, 56}) EXPECT_LT(f(1, i), f0(1, i) - 0.01) << "landmark " << i << " opens";
  for (int i : {0, 16, 17, 26, 27, 30, 33, 36, 45, 51, 62}) EXPECT_LT(Distance(f - f0, i, i), 1e-12) << i;
  EXPECT_GT(f(1, 62) - f(1, 66), 0.02);  // lips apart
  EXPECT_TRUE(Body25(open).isApprox(b0, 1e-12));
  EXPECT_TRUE(LeftHand(open).isApprox(h0, 1e-12));

  // Every expression coefficient moves some face landmark and nothing else.
  const Eigen::MatrixXd& e = Model().data().expression_dirs;
  EXPECT_TRUE(e.topRows(3 * (MeshCount() + builtin::kFaceMarker)).isZero(0.0));
  EXPECT_TRUE(Model().data().joint_expression_dirs.isZero(0.0));
  for (int c = 0; c < smplx::kExpressionCount; ++c) {
    BodyModelParams p;
    p.expression(c) = 1.0;
    EXPECT_GT((Face(p) - f0).colwise().norm().maxCoeff(), 0.003) << "expression " << c;
    EXPECT_TRUE(Body25(p).col(kNeck25).isApprox(b0.col(kNeck25), 1e-12));
    EXPECT_LT((Body25(p) - b0).norm(), 1e-12) << "expression " << c << " moves the body";
    EXPECT_LT((Mesh(p) - Mesh(rest)).norm(), 1e-12);
  }
  const auto with = [](int c) {
    BodyModelParams p;
    p.expression(c) = 1.0;
    return Face(p);
  };
  EXPECT_GT(with(0)(1, 48), f0(1, 48) + 0.003);                      // smile: corners up
  EXPECT_GT(Distance(with(1), 62, 66), Distance(f0, 62, 66) + 0.008);  // mouth open
  EXPECT_LT(Distance(with(2), 48, 54), Distance(f0, 48, 54) - 0.01);   // pucker
  EXPECT_GT(with(3)(1, 19), f0(1, 19) + 0.004);                      // brow raise
  EXPECT_LT(Distance(with(4), 21, 22), Distance(f0, 21, 22) - 0.004);  // furrow
  EXPECT_LT(Distance(with(5), 44, 46), 0.0015);                        // blink left closes 42-47
  EXPECT_LT(Distance(with(6), 37, 41), 0.0015);                        // blink right closes 36-41
  EXPECT_NEAR(Distance(with(5), 37, 41), Distance(f0, 37, 41), 1e-12);
  EXPECT_LT(with(7)(1, 54), f0(1, 54) - 0.004);                      // frown
  EXPECT_GT(Distance(with(8), 4, 12), Distance(f0, 4, 12) + 0.01);     // cheek puff
  EXPECT_GT(with(9)(0, 57), f0(0, 57) + 0.005);                      // mouth shift left
}

}  // namespace
}  // namespace tcap
