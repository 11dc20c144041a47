#include "fusion/fitting/person_fitter.h"

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "common/geometry/rotation.h"
#include "fusion/fitting/body_initializer.h"
#include "fusion/fitting/fitting_costs.h"
#include "fusion/fitting/joint_limits.h"
#include "common/metrics/stopwatch.h"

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

// Adds `points` (with their targets and weights) as residual blocks, one per group of
// points that move with the same segments (see ModelPointCost).
void AddPointResiduals(ceres::Problem* problem, ModelState* state, const std::vector<int>& points, const Camera* camera,
                       const Eigen::MatrixXd& targets, const std::vector<double>& sqrt_weights, double huber_pixels) {
  std::vector<bool> done(points.size(), false);
  for (size_t i = 0; i < points.size(); ++i) {
    if (done[i]) continue;
    std::vector<int> group;
    std::vector<double> weights;
    std::vector<int> columns;
    for (size_t k = i; k < points.size(); ++k) {
      if (done[k] || state->SegmentsOf(points[k]) != state->SegmentsOf(points[i])) continue;
      done[k] = true;
      group.push_back(points[k]);
      weights.push_back(sqrt_weights[k]);
      columns.push_back(static_cast<int>(k));
    }
    Eigen::MatrixXd group_targets(targets.rows(), group.size());
    for (size_t g = 0; g < group.size(); ++g) group_targets.col(g) = targets.col(columns[g]);
    std::vector<double*> blocks;
    for (int s : state->SegmentsOf(group[0])) blocks.push_back(state->SegmentBlock(s));
    problem->AddResidualBlock(new ModelPointCost(state, group, camera, group_targets, weights, huber_pixels), nullptr,
                              blocks);
  }
}

// E_b3d: the BODY_25 keypoints against the tracked skeleton, weighted by confidence.
// Appends the keypoints used to `used`.
void AddBody3dTerm(ceres::Problem* problem, ModelState* state, const Skeleton3D& skeleton,
                   const FittingOptions& options, std::vector<int>* used) {
  std::vector<int> points;
  std::vector<double> weights;
  Eigen::MatrixXd targets(3, 25);
  for (int j = 0; j < 25; ++j) {
    const double confidence = skeleton.joints(3, j);
    if (!(confidence >= options.min_body_confidence)) continue;
    targets.col(points.size()) = skeleton.joints.col(j).head<3>();
    points.push_back(j);
    weights.push_back(std::sqrt(options.body_3d_weight * confidence));
  }
  if (points.empty()) return;
  targets.conservativeResize(3, points.size());
  AddPointResiduals(problem, state, points, nullptr, targets, weights, 0.0);
  used->insert(used->end(), points.begin(), points.end());
}

// The segments some data residual of `points` moves.
std::set<int> SegmentsUsed(const ModelState& state, const std::vector<int>& points) {
  std::set<int> segments;
  for (int i : points) segments.insert(state.SegmentsOf(i).begin(), state.SegmentsOf(i).end());
  return segments;
}

bool IsHandEntry(int entry);

// The regularisers of every segment in `segments`: the pose prior (E_pri, towards zero for
// the body, jaw and eyes), the hand prior (E_theta_h, towards `hand_target` for the fingers
// and wrists), the shape
// and expression priors (E_beta, E_eps), temporal smoothness towards `previous`, and the
// anatomical joint limits. Two quadratic pulls on one entry are merged into one residual:
// w1 (x - a)^2 + w2 (x - b)^2 = (w1 + w2) (x - (w1 a + w2 b) / (w1 + w2))^2 + const.
void AddRegularisers(ceres::Problem* problem, ModelState* state, const std::set<int>& segments,
                     const FittingOptions& o, const BodyModelParams& hand_target, const BodyModelParams* previous) {
  const auto hand = hand_target.ToVector();
  const Eigen::Matrix<double, smplx::kParamCount, 1> last =
      previous ? previous->ToVector() : Eigen::Matrix<double, smplx::kParamCount, 1>::Zero();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix<double, smplx::kParamCount, 1> lower, upper;
  lower.setConstant(-inf);
  upper.setConstant(inf);
  for (const JointLimit& limit : AnatomicalJointLimits()) {
    lower.segment<3>(smplx::kPoseOffset + 3 * limit.joint) = limit.lower;
    upper.segment<3>(smplx::kPoseOffset + 3 * limit.joint) = limit.upper;
  }
  for (int s : segments) {
    const std::vector<int>& entries = ModelState::Segments()[s].entries;
    const int n = static_cast<int>(entries.size());
    Eigen::VectorXd target(n), sqrt_weight(n), lo(n), hi(n);
    for (int k = 0; k < n; ++k) {
      const int e = entries[k];
      double w1 = 0, a = 0, w2 = 0;
      if (e >= smplx::kExpressionOffset) {
        w1 = o.expression_prior_weight;
      } else if (e >= smplx::kBetasOffset) {
        w1 = o.shape_prior_weight;
        w2 = previous ? o.temporal_shape_weight : 0.0;
      } else {
        if (IsHandEntry(e)) {
          w1 = o.hand_prior_weight;
          a = hand(e);
        } else if (e >= smplx::kPoseOffset + 3) {
          w1 = o.pose_prior_weight;
        }
        w2 = previous ? o.temporal_pose_weight : 0.0;
      }
      const double w = w1 + w2;
      target(k) = w > 0 ? (w1 * a + w2 * last(e)) / w : 0.0;
      sqrt_weight(k) = std::sqrt(w);
      lo(k) = lower(e);
      hi(k) = upper(e);
    }
    double* block = state->SegmentBlock(s);
    if (sqrt_weight.maxCoeff() > 0) problem->AddResidualBlock(new LinearPriorCost(target, sqrt_weight), nullptr, block);
    if (lo.maxCoeff() > -inf || hi.minCoeff() < inf) {
      problem->AddResidualBlock(new JointLimitCost(lo, hi, std::sqrt(o.joint_limit_weight)), nullptr, block);
    }
  }
}

// Entries regularised towards the stage-1 hand pose: the fingers and the wrists (the
// wrist's orientation comes with the hand, from the regression or the previous frame; no
// body keypoint constrains it, so a prior towards zero would undo it).
bool IsHandEntry(int entry) {
  const int joint = (entry - smplx::kPoseOffset) / 3;
  if (entry < smplx::kPoseOffset || entry >= smplx::kBetasOffset) return false;
  return joint >= smplx::kLeftHandFirstJoint || joint == smplx::kLeftWrist || joint == smplx::kRightWrist;
}

ceres::Solver::Options SolverOptions(int iterations) {
  ceres::Solver::Options o;
  // Sparse normal equations (each keypoint couples only its own chain); Eigen's simplicial
  // Cholesky has less set-up than CHOLMOD for a system this small (188 unknowns).
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  o.max_num_iterations = iterations;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.function_tolerance = 1e-4;  // relative cost decrease: warm-started fits settle in a few steps
  o.parameter_tolerance = 1e-7;
  return o;
}

ceres::Problem::Options ProblemOptions(ModelState* state) {
  ceres::Problem::Options o;
  o.evaluation_callback = state;
  o.disable_all_safety_checks = true;  // the residual blocks are built here, consistently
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
  const BodyModelParams init = previous ? *previous : InitializeFromSkeleton(model_, skeleton);
  body_state_.SetParams(init);
  ceres::Problem problem(ProblemOptions(&body_state_));
  std::vector<int> used;
  AddBody3dTerm(&problem, &body_state_, skeleton, options_, &used);
  if (used.empty()) {
    result->params = init;
    return;
  }
  // Stage 1 holds the hands where they are: their own prior targets are their current values.
  AddRegularisers(&problem, &body_state_, SegmentsUsed(body_state_, used), options_, init, previous);
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(options_.stage1_iterations), &problem, &summary);
  result->params = body_state_.Params();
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
  total_state_.SetParams(result->params);
  ceres::Problem problem(ProblemOptions(&total_state_));
  std::vector<int> used;
  AddBody3dTerm(&problem, &total_state_, *input.skeleton, options_, &used);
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
    std::vector<int> points;
    std::vector<double> weights;
    Eigen::MatrixXd targets(2, part->keypoints.cols());
    for (int k = 0; k < part->keypoints.cols(); ++k) {
      const double confidence = part->keypoints(2, k);
      if (!(confidence >= options_.min_part_confidence)) continue;
      targets.col(points.size()) = part->keypoints.col(k).head<2>();
      points.push_back(offset + k);
      weights.push_back(std::sqrt(weight * confidence));
    }
    if (points.empty()) continue;
    targets.conservativeResize(2, points.size());
    AddPointResiduals(&problem, &total_state_, points, &cameras_[part->view], targets, weights, options_.huber_pixels);
    used.insert(used.end(), points.begin(), points.end());
    ++(face ? result->face_views : result->hand_views);
    if (part->part == BodyPart::kLeftHand) ++result->left_hand_views;
  }
  if (result->hand_views + result->face_views == 0) return;  // nothing beyond stage 1 to fit

  AddRegularisers(&problem, &total_state_, SegmentsUsed(total_state_, used), options_, hand_target, input.previous);
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(options_.stage2_iterations), &problem, &summary);
  result->params = total_state_.Params();
  result->final_cost = summary.final_cost;
  result->stage2_ms = MillisecondsSince(start);
}

}  // namespace tcap
