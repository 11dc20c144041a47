#include "fusion/fitting/person_fitter.h"

#include <ceres/loss_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "fusion/fitting/body_initializer.h"
#include "fusion/fitting/fitting_costs.h"
#include "fusion/fitting/joint_limits.h"

namespace tcap {
namespace {

std::vector<ModelPoint> Concatenate(const ModelKeypoints& k, int* left, int* right, int* face) {
  std::vector<ModelPoint> points = k.body25;
  *left = static_cast<int>(points.size());
  points.insert(points.end(), k.left_hand.begin(), k.left_hand.end());
  *right = static_cast<int>(points.size());
  points.insert(points.end(), k.right_hand.begin(), k.right_hand.end());
  *face = static_cast<int>(points.size());
  points.insert(points.end(), k.face68.begin(), k.face68.end());
  return points;
}

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double*> BlockPointers(ModelState& state, int point) {
  std::vector<double*> blocks;
  for (const ParameterBlockSpan& span : state.BlocksOf(point)) blocks.push_back(state.Block(span));
  return blocks;
}

// Joints whose rotation some data residual of `points` moves.
std::set<int> ObservedJoints(const ModelState& state, const std::vector<int>& points) {
  std::set<int> joints;
  for (int i : points) {
    for (const ParameterBlockSpan& span : state.BlocksOf(i)) {
      if (span.offset >= smplx::kPoseOffset && span.offset < smplx::kBetasOffset) {
        joints.insert((span.offset - smplx::kPoseOffset) / 3);
      }
    }
  }
  return joints;
}

bool IsHandJoint(int j) { return j >= smplx::kLeftHandFirstJoint; }

ceres::Solver::Options SolverOptions(int iterations) {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  o.max_num_iterations = iterations;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.function_tolerance = 1e-6;
  o.parameter_tolerance = 1e-7;
  return o;
}

ceres::Problem::Options ProblemOptions(ModelState* state) {
  ceres::Problem::Options o;
  o.evaluation_callback = state;
  return o;
}

}  // namespace

PersonFitter::PersonFitter(const BodyModel& model, const std::vector<Camera>& cameras, const FittingOptions& options)
    : model_(model),
      cameras_(cameras),
      options_(options),
      body_state_(model, model.keypoints().body25),
      total_state_(model, Concatenate(model.keypoints(), &left_hand_offset_, &right_hand_offset_, &face_offset_)) {
  options_.Validate();
  if (model.keypoints().body25.size() != 25) {
    throw std::invalid_argument("PersonFitter: model '" + model.name() + "' defines no BODY_25 keypoints");
  }
  if (model.keypoints().left_hand.empty()) left_hand_offset_ = right_hand_offset_ = -1;
  if (model.keypoints().face68.empty()) face_offset_ = -1;
}

PersonFitResult PersonFitter::Fit(const PersonFitInput& input) {
  if (!input.skeleton || input.skeleton->joints.cols() != 25) {
    throw std::invalid_argument("PersonFitter::Fit: needs a BODY_25 skeleton (25 joints)");
  }
  for (const PartObservation* part : input.parts) {
    if (part->view < 0 || part->view >= static_cast<int>(cameras_.size())) {
      throw std::invalid_argument("PersonFitter::Fit: part observation of view " + std::to_string(part->view) +
                                  " outside the rig of " + std::to_string(cameras_.size()) + " cameras");
    }
    if (part->keypoints.cols() != BodyPartKeypointCount(part->part)) {
      throw std::invalid_argument("PersonFitter::Fit: " + std::string(BodyPartName(part->part)) + " observation has " +
                                  std::to_string(part->keypoints.cols()) + " keypoints, expected " +
                                  std::to_string(BodyPartKeypointCount(part->part)));
    }
  }
  PersonFitResult result;
  RunStage1(*input.skeleton, input.previous, &result);
  InitialiseHands(input.parts, input.previous, &result.params);
  const BodyModelParams hand_target = result.params;
  if (options_.run_stage2) RunStage2(input, hand_target, &result);
  return result;
}

void PersonFitter::RunStage1(const Skeleton3D& skeleton, const BodyModelParams* previous, PersonFitResult* result) {
  const auto start = std::chrono::steady_clock::now();
  BodyModelParams init = previous ? *previous : InitializeFromSkeleton(model_, skeleton);
  const auto init_vector = init.ToVector();
  std::copy(init_vector.data(), init_vector.data() + smplx::kParamCount, body_state_.params());

  ceres::Problem problem(ProblemOptions(&body_state_));
  std::vector<int> used;
  for (int j = 0; j < 25; ++j) {
    const double confidence = skeleton.joints(3, j);
    if (!(confidence >= options_.min_body_confidence)) continue;
    problem.AddResidualBlock(new ModelPointCost(&body_state_, j, nullptr, skeleton.joints.col(j).head<3>(),
                                                std::sqrt(options_.body_3d_weight * confidence)),
                             nullptr, BlockPointers(body_state_, j));
    used.push_back(j);
  }
  if (used.empty()) {
    result->params = init;
    return;
  }
  for (int j : ObservedJoints(body_state_, used)) {
    double* block = body_state_.Block(ModelState::JointRotation(j));
    if (j > 0) problem.AddResidualBlock(new LinearPriorCost(Eigen::Vector3d::Zero(), std::sqrt(options_.pose_prior_weight)), nullptr, block);
    if (previous) {
      problem.AddResidualBlock(new LinearPriorCost(previous->pose.col(j), std::sqrt(options_.temporal_pose_weight)), nullptr, block);
    }
  }
  for (const JointLimit& limit : AnatomicalJointLimits()) {
    if (IsHandJoint(limit.joint)) continue;
    problem.AddResidualBlock(new JointLimitCost(limit.lower, limit.upper, std::sqrt(options_.joint_limit_weight)), nullptr,
                             body_state_.Block(ModelState::JointRotation(limit.joint)));
  }
  double* betas = body_state_.Block(ModelState::Betas());
  problem.AddResidualBlock(new LinearPriorCost(Eigen::VectorXd::Zero(smplx::kShapeCount), std::sqrt(options_.shape_prior_weight)), nullptr, betas);
  if (previous) {
    problem.AddResidualBlock(new LinearPriorCost(previous->betas, std::sqrt(options_.temporal_shape_weight)), nullptr, betas);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(options_.stage1_iterations), &problem, &summary);
  result->params = BodyModelParams::FromVector(body_state_.params());
  result->final_cost = summary.final_cost;
  result->stage1_ms = MillisecondsSince(start);
}

void PersonFitter::InitialiseHands(const std::vector<const PartObservation*>& parts, const BodyModelParams* previous,
                                   BodyModelParams* params) const {
  const PosedBody posed = model_.Pose(*params, false);
  for (const BodyPart side : {BodyPart::kLeftHand, BodyPart::kRightHand}) {
    const bool left = side == BodyPart::kLeftHand;
    const int first = left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
    const int wrist = left ? smplx::kLeftWrist : smplx::kRightWrist;
    const PartObservation* best = nullptr;
    if (options_.hands_from_regression) {
      for (const PartObservation* part : parts) {
        if (part->part != side || part->regressed_pose.size() != 3 * smplx::kHandJointCount) continue;
        if ((part->zeta + part->xi) / 2 < options_.min_hand_score) continue;
        if (!best || part->zeta + part->xi > best->zeta + best->xi) best = part;
      }
    }
    if (best) {
      params->SetJoints(first, best->regressed_pose);
      const Eigen::Matrix3d world_from_hand =
          cameras_[best->view].R().transpose() * AxisAngleToMatrix(best->regressed_orientation);
      const Eigen::Matrix3d& parent = posed.rotations[smplx::Parents()[wrist]];
      params->pose.col(wrist) = MatrixToAxisAngle(parent.transpose() * world_from_hand);
    } else if (previous) {
      params->SetJoints(first, left ? previous->left_hand_pose() : previous->right_hand_pose());
      params->pose.col(wrist) = previous->pose.col(wrist);
    } else {
      params->SetJoints(first, left ? model_.data().left_hand_mean : model_.data().right_hand_mean);
    }
  }
}

void PersonFitter::RunStage2(const PersonFitInput& input, const BodyModelParams& hand_target, PersonFitResult* result) {
  const auto start = std::chrono::steady_clock::now();
  const auto init_vector = result->params.ToVector();
  std::copy(init_vector.data(), init_vector.data() + smplx::kParamCount, total_state_.params());
  ceres::Problem problem(ProblemOptions(&total_state_));
  std::vector<int> used;
  const Skeleton3D& skeleton = *input.skeleton;
  for (int j = 0; j < 25; ++j) {
    const double confidence = skeleton.joints(3, j);
    if (!(confidence >= options_.min_body_confidence)) continue;
    problem.AddResidualBlock(new ModelPointCost(&total_state_, j, nullptr, skeleton.joints.col(j).head<3>(),
                                                std::sqrt(options_.body_3d_weight * confidence)),
                             nullptr, BlockPointers(total_state_, j));
    used.push_back(j);
  }
  for (const PartObservation* part : input.parts) {
    const bool face = part->part == BodyPart::kFace;
    if (face ? (!options_.use_face_landmarks || face_offset_ < 0)
             : (!options_.use_hand_keypoints || left_hand_offset_ < 0)) {
      continue;
    }
    double weight = options_.face_2d_weight;
    if (!face) {
      const double score = (part->zeta + part->xi) / 2;
      if (score < options_.min_hand_score) continue;
      weight = options_.hand_2d_weight * score;
    }
    const int offset = face ? face_offset_ : part->part == BodyPart::kLeftHand ? left_hand_offset_ : right_hand_offset_;
    const Camera* camera = &cameras_[part->view];
    int added = 0;
    for (int k = 0; k < part->keypoints.cols(); ++k) {
      const double confidence = part->keypoints(2, k);
      if (!(confidence >= options_.min_part_confidence)) continue;
      const double sqrt_weight = std::sqrt(weight * confidence);
      problem.AddResidualBlock(
          new ModelPointCost(&total_state_, offset + k, camera, part->keypoints.col(k).head<2>(), sqrt_weight),
          new ceres::HuberLoss(sqrt_weight * options_.huber_pixels), BlockPointers(total_state_, offset + k));
      used.push_back(offset + k);
      ++added;
    }
    if (added > 0) ++(face ? result->face_views : result->hand_views);
  }
  if (result->hand_views + result->face_views == 0) return;  // nothing beyond stage 1 to fit

  const BodyModelParams* previous = input.previous;
  for (int j : ObservedJoints(total_state_, used)) {
    double* block = total_state_.Block(ModelState::JointRotation(j));
    if (IsHandJoint(j)) {
      problem.AddResidualBlock(new LinearPriorCost(hand_target.pose.col(j), std::sqrt(options_.hand_prior_weight)), nullptr, block);
    } else if (j > 0) {
      problem.AddResidualBlock(new LinearPriorCost(Eigen::Vector3d::Zero(), std::sqrt(options_.pose_prior_weight)), nullptr, block);
    }
    if (previous) {
      problem.AddResidualBlock(new LinearPriorCost(previous->pose.col(j), std::sqrt(options_.temporal_pose_weight)), nullptr, block);
    }
  }
  for (const JointLimit& limit : AnatomicalJointLimits()) {
    problem.AddResidualBlock(new JointLimitCost(limit.lower, limit.upper, std::sqrt(options_.joint_limit_weight)), nullptr,
                             total_state_.Block(ModelState::JointRotation(limit.joint)));
  }
  double* betas = total_state_.Block(ModelState::Betas());
  problem.AddResidualBlock(new LinearPriorCost(Eigen::VectorXd::Zero(smplx::kShapeCount), std::sqrt(options_.shape_prior_weight)), nullptr, betas);
  if (previous) {
    problem.AddResidualBlock(new LinearPriorCost(previous->betas, std::sqrt(options_.temporal_shape_weight)), nullptr, betas);
  }
  if (problem.HasParameterBlock(total_state_.Block(ModelState::Expression()))) {
    problem.AddResidualBlock(new LinearPriorCost(Eigen::VectorXd::Zero(smplx::kExpressionCount), std::sqrt(options_.expression_prior_weight)),
                             nullptr, total_state_.Block(ModelState::Expression()));
  }
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(options_.stage2_iterations), &problem, &summary);
  result->params = BodyModelParams::FromVector(total_state_.params());
  result->final_cost = summary.final_cost;
  result->stage2_ms = MillisecondsSince(start);
}

}  // namespace tcap
