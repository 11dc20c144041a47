#include "common/body_model/model_point_evaluator.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/common/body_model/random_body_model.h"

namespace tcap {
namespace {

std::vector<ModelPoint> MixedPoints(int vertex_count) {
  std::vector<ModelPoint> points;
  for (int j = 0; j < smplx::kJointCount; j += 3) points.push_back(ModelPoint::Joint(j));
  for (int v = 0; v < vertex_count; v += 7) points.push_back(ModelPoint::Vertex(v));
  points.push_back(ModelPoint{-1, {{1, 0.2}, {5, 0.3}, {9, 0.5}}});  // a barycentric point
  return points;
}

TEST(ModelPointEvaluator, MatchesTheFullForwardPassWithoutCorrectives) {
  const BodyModel model(testing::RandomBodyModelData(60, 3, false));
  std::mt19937 rng(4);
  const BodyModelParams params = testing::RandomParams(rng, 0.5);
  const PosedBody posed = model.Pose(params);
  ModelPointEvaluator evaluator(model, MixedPoints(model.vertex_count()));
  Eigen::Matrix3Xd positions;
  const auto vector = params.ToVector();
  evaluator.Evaluate(vector.data(), &positions, nullptr);
  int i = 0;
  for (int j = 0; j < smplx::kJointCount; j += 3) EXPECT_LT((positions.col(i++) - posed.joints.col(j)).norm(), 1e-12);
  for (int v = 0; v < model.vertex_count(); v += 7) EXPECT_LT((positions.col(i++) - posed.vertices.col(v)).norm(), 1e-12);
  const Eigen::Vector3d bary = 0.2 * posed.vertices.col(1) + 0.3 * posed.vertices.col(5) + 0.5 * posed.vertices.col(9);
  EXPECT_LT((positions.col(i) - bary).norm(), 1e-12);
}

TEST(ModelPointEvaluator, RestPoseIsTheTemplatePlusTranslation) {
  const BodyModel model(testing::RandomBodyModelData(30, 5, true));
  BodyModelParams params;
  params.transl = Eigen::Vector3d(1, 2, 3);
  const PosedBody posed = model.Pose(params);
  for (int j = 0; j < smplx::kJointCount; ++j) {
    EXPECT_LT((posed.joints.col(j) - model.data().joint_template.col(j) - params.transl).norm(), 1e-12);
  }
  for (int v = 0; v < model.vertex_count(); ++v) {  // pose correctives vanish at R = I
    EXPECT_LT((posed.vertices.col(v) - model.data().vertex_template.col(v) - params.transl).norm(), 1e-12);
  }
}

TEST(ModelPointEvaluator, JacobianMatchesCentralDifferences) {
  const BodyModel model(testing::RandomBodyModelData(60, 7, false));
  ModelPointEvaluator evaluator(model, MixedPoints(model.vertex_count()));
  std::mt19937 rng(8);
  for (int trial = 0; trial < 3; ++trial) {
    const auto x = testing::RandomParams(rng, 0.8).ToVector();
    Eigen::Matrix3Xd positions;
    ModelPointEvaluator::Jacobian jacobian;
    evaluator.Evaluate(x.data(), &positions, &jacobian);
    const double h = 1e-6;
    for (int k = 0; k < smplx::kParamCount; ++k) {
      auto plus = x, minus = x;
      plus(k) += h;
      minus(k) -= h;
      Eigen::Matrix3Xd p_plus, p_minus;
      evaluator.Evaluate(plus.data(), &p_plus, nullptr);
      evaluator.Evaluate(minus.data(), &p_minus, nullptr);
      const Eigen::Matrix3Xd numeric = (p_plus - p_minus) / (2 * h);
      for (int i = 0; i < evaluator.point_count(); ++i) {
        EXPECT_LT((jacobian.block<3, 1>(3 * i, k) - numeric.col(i)).norm(), 1e-6)
            << "point " << i << " parameter " << k;
      }
    }
  }
}

TEST(ModelPointEvaluator, PoseJointsAreTheChainOfTheInfluences) {
  const BodyModel model(testing::RandomBodyModelData(20, 9, false));
  ModelPointEvaluator evaluator(model, {ModelPoint::Joint(smplx::kLeftWrist)});
  const std::vector<int> expected = {smplx::kPelvis, smplx::kSpine1, smplx::kSpine2, smplx::kSpine3,
                                     smplx::kLeftCollar, smplx::kLeftShoulder, smplx::kLeftElbow, smplx::kLeftWrist};
  EXPECT_EQ(evaluator.PoseJoints(0), expected);
  EXPECT_FALSE(evaluator.DependsOnExpression(0));
  ModelPointEvaluator jaw(model, {ModelPoint::Joint(smplx::kJaw)});
  EXPECT_TRUE(jaw.DependsOnExpression(0));
}

TEST(ModelPointEvaluator, RejectsPointsOutsideTheModel) {
  const BodyModel model(testing::RandomBodyModelData(20, 9, false));
  EXPECT_THROW(ModelPointEvaluator(model, {ModelPoint::Vertex(20)}), std::invalid_argument);
  EXPECT_THROW(ModelPointEvaluator(model, {ModelPoint{}}), std::invalid_argument);
  EXPECT_THROW(ModelPointEvaluator(model, {ModelPoint::Joint(55)}), std::invalid_argument);
}

TEST(BodyModel, RejectsInconsistentData) {
  BodyModelData d = testing::RandomBodyModelData(20, 9, false);
  d.skin[3][0].weight += 0.5;
  try {
    BodyModel model(d);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("skin"), std::string::npos);
  }
  d = testing::RandomBodyModelData(20, 9, false);
  d.shape_dirs.resize(10, 10);
  EXPECT_THROW(BodyModel{d}, std::invalid_argument);
}

TEST(BodyModelParams, FlatVectorRoundTripsAndNamedArraysAreSmplxOrder) {
  std::mt19937 rng(1);
  const BodyModelParams p = testing::RandomParams(rng, 1.0);
  const auto v = p.ToVector();
  const BodyModelParams q = BodyModelParams::FromVector(v.data());
  EXPECT_EQ(p.pose, q.pose);
  EXPECT_EQ(p.transl, q.transl);
  EXPECT_EQ(p.betas, q.betas);
  EXPECT_EQ(p.expression, q.expression);
  EXPECT_EQ(p.body_pose().size(), 63);
  EXPECT_EQ(p.body_pose().head<3>(), p.pose.col(1));
  EXPECT_EQ(p.left_hand_pose().head<3>(), p.pose.col(smplx::kLeftIndex1));
  EXPECT_EQ(p.right_hand_pose().tail<3>(), p.pose.col(smplx::kRightThumb3));
  EXPECT_EQ(smplx::JointIndex("right_thumb3"), smplx::kRightThumb3);
  EXPECT_EQ(smplx::JointName(smplx::kJaw), "jaw");
}

}  // namespace
}  // namespace tcap
