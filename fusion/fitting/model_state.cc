#include "fusion/fitting/model_state.h"

#include <algorithm>

namespace tcap {
namespace {

std::vector<ParameterSegment> MakeSegments() {
  using namespace smplx;
  const auto joints = [](std::initializer_list<int> list) {
    ParameterSegment s;
    for (int j : list) {
      for (int a = 0; a < 3; ++a) s.entries.push_back(kPoseOffset + 3 * j + a);
    }
    return s;
  };
  std::vector<ParameterSegment> segments;
  ParameterSegment root = joints({kPelvis});
  root.entries.insert(root.entries.begin(), {kTranslOffset, kTranslOffset + 1, kTranslOffset + 2});
  segments.push_back(root);
  segments.push_back(joints({kSpine1, kSpine2, kSpine3}));
  segments.push_back(joints({kLeftHip, kLeftKnee, kLeftAnkle, kLeftFoot}));
  segments.push_back(joints({kRightHip, kRightKnee, kRightAnkle, kRightFoot}));
  segments.push_back(joints({kNeck, kHead}));
  segments.push_back(joints({kJaw, kLeftEye, kRightEye}));
  segments.push_back(joints({kLeftCollar, kLeftShoulder, kLeftElbow, kLeftWrist}));
  segments.push_back(joints({kRightCollar, kRightShoulder, kRightElbow, kRightWrist}));
  for (int first : {kLeftHandFirstJoint, kRightHandFirstJoint}) {
    for (int finger = 0; finger < 5; ++finger) segments.push_back(joints({first + 3 * finger, first + 3 * finger + 1, first + 3 * finger + 2}));
  }
  ParameterSegment betas, expression;
  for (int i = 0; i < kShapeCount; ++i) betas.entries.push_back(kBetasOffset + i);
  for (int i = 0; i < kExpressionCount; ++i) expression.entries.push_back(kExpressionOffset + i);
  segments.push_back(betas);
  segments.push_back(expression);
  return segments;
}

std::vector<int> MakeSegmentOfEntry() {
  std::vector<int> of(smplx::kParamCount, -1);
  const auto& segments = ModelState::Segments();
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    for (int e : segments[s].entries) of[e] = s;
  }
  return of;
}

}  // namespace

const std::vector<ParameterSegment>& ModelState::Segments() {
  static const std::vector<ParameterSegment> segments = MakeSegments();
  return segments;
}

int ModelState::SegmentOfEntry(int entry) {
  static const std::vector<int> of = MakeSegmentOfEntry();
  return of[entry];
}

ModelState::ModelState(const BodyModel& model, std::vector<ModelPoint> points) : evaluator_(model, std::move(points)) {
  const auto& segments = Segments();
  int offset = 0;
  for (const ParameterSegment& s : segments) {
    segment_offset_.push_back(offset);
    offset += static_cast<int>(s.entries.size());
  }
  storage_.assign(offset, 0.0);
  segments_of_point_.resize(evaluator_.point_count());
  for (int i = 0; i < evaluator_.point_count(); ++i) {
    std::vector<int>& of = segments_of_point_[i];
    of.push_back(SegmentOfEntry(smplx::kTranslOffset));
    for (int j : evaluator_.PoseJoints(i)) of.push_back(SegmentOfEntry(smplx::kPoseOffset + 3 * j));
    of.push_back(SegmentOfEntry(smplx::kBetasOffset));
    if (evaluator_.DependsOnExpression(i)) of.push_back(SegmentOfEntry(smplx::kExpressionOffset));
    std::sort(of.begin(), of.end());
    of.erase(std::unique(of.begin(), of.end()), of.end());
  }
  flat_.setZero();
}

void ModelState::SetParams(const BodyModelParams& params) {
  flat_ = params.ToVector();
  const auto& segments = Segments();
  for (size_t s = 0; s < segments.size(); ++s) {
    for (size_t k = 0; k < segments[s].entries.size(); ++k) storage_[segment_offset_[s] + k] = flat_(segments[s].entries[k]);
  }
  have_jacobian_ = false;
}

BodyModelParams ModelState::Params() const {
  Eigen::Matrix<double, smplx::kParamCount, 1> flat;
  const auto& segments = Segments();
  for (size_t s = 0; s < segments.size(); ++s) {
    for (size_t k = 0; k < segments[s].entries.size(); ++k) flat(segments[s].entries[k]) = storage_[segment_offset_[s] + k];
  }
  return BodyModelParams::FromVector(flat.data());
}

void ModelState::PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) {
  if (!new_evaluation_point && (have_jacobian_ || !evaluate_jacobians)) return;
  const auto& segments = Segments();
  for (size_t s = 0; s < segments.size(); ++s) {
    for (size_t k = 0; k < segments[s].entries.size(); ++k) flat_(segments[s].entries[k]) = storage_[segment_offset_[s] + k];
  }
  evaluator_.Evaluate(flat_.data(), &positions_, evaluate_jacobians ? &jacobian_ : nullptr);
  have_jacobian_ = evaluate_jacobians;
}

}  // namespace tcap
