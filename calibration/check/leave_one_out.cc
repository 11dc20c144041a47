#include "calibration/check/leave_one_out.h"

#include <stdexcept>
#include <string>

#include "common/geometry/triangulation.h"
#include "fusion/quality/reprojection_error.h"

namespace tcap {
namespace {

/// Per person and joint, the confident detections matched to it: [person][joint][view].
using MatchedKeypoints = std::vector<std::vector<std::vector<ViewObservation>>>;

MatchedKeypoints MatchPeople(const std::vector<Camera>& cameras, const FrameDetections& views,
                             const std::vector<Skeleton3D>& people, int joints, const CalibrationCheckOptions& options) {
  quality::QualityOptions gate;
  gate.gate_fraction = options.gate_fraction;
  gate.gate_min_px = options.gate_min_px;
  gate.min_candidate_score = 0.0;  // a weak candidate nearest the person must not give way to a farther one
  MatchedKeypoints matched(people.size(), std::vector<std::vector<ViewObservation>>(joints));
  for (size_t v = 0; v < cameras.size(); ++v) {
    std::vector<quality::ProjectedPerson> projected;
    for (const Skeleton3D& person : people) projected.push_back(quality::ProjectPerson(cameras[v], person, gate));
    for (int j = 0; j < joints; ++j) {
      const std::vector<JointCandidate>& candidates = views[v].candidates[j];
      const std::vector<int> match = quality::MatchJointCandidates(projected, candidates, j, gate);
      for (size_t k = 0; k < people.size(); ++k) {
        if (match[k] < 0 || candidates[match[k]].score < options.min_score) continue;
        const JointCandidate& c = candidates[match[k]];
        matched[k][j].push_back({static_cast<int>(v), c.pixel, c.score});
      }
    }
  }
  return matched;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> LeaveOneOutResiduals(const std::vector<Camera>& cameras, const FrameDetections& views,
                                                      const std::vector<Skeleton3D>& people,
                                                      const CalibrationCheckOptions& options,
                                                      const std::vector<bool>& untrusted) {
  options.Validate();
  if (views.size() != cameras.size())
    throw std::invalid_argument("LeaveOneOutResiduals: " + std::to_string(views.size()) + " views for " +
                                std::to_string(cameras.size()) + " cameras");
  if (!untrusted.empty() && untrusted.size() != cameras.size())
    throw std::invalid_argument("LeaveOneOutResiduals: " + std::to_string(untrusted.size()) + " untrusted flags for " +
                                std::to_string(cameras.size()) + " cameras");
  std::vector<std::vector<Eigen::Vector2d>> residuals(cameras.size());
  if (views.empty() || people.empty()) return residuals;
  const int joints = static_cast<int>(views[0].candidates.size());
  for (size_t v = 1; v < views.size(); ++v)
    if (static_cast<int>(views[v].candidates.size()) != joints)
      throw std::invalid_argument("LeaveOneOutResiduals: view " + std::to_string(v) + " has " +
                                  std::to_string(views[v].candidates.size()) + " joints, view 0 " +
                                  std::to_string(joints));
  for (const Skeleton3D& person : people)
    if (person.joints.cols() != joints)
      throw std::invalid_argument("LeaveOneOutResiduals: person " + std::to_string(person.id) + " has " +
                                  std::to_string(person.joints.cols()) + " joints, the views " + std::to_string(joints));
  TriangulationOptions support;
  support.outlier_threshold_px = options.support_outlier_px;
  for (const auto& person : MatchPeople(cameras, views, people, joints, options)) {
    for (const std::vector<ViewObservation>& seen : person) {
      if (static_cast<int>(seen.size()) < options.min_views) continue;
      for (size_t left_out = 0; left_out < seen.size(); ++left_out) {
        std::vector<ViewObservation> others;
        for (size_t i = 0; i < seen.size(); ++i)
          if (i != left_out && (untrusted.empty() || !untrusted[seen[i].camera])) others.push_back(seen[i]);
        // Two views always agree on a point; their own error says whether they agree well.
        const TriangulatedPoint point = Triangulate(cameras, others, support);
        if (!point.valid || point.reprojection_error_px > options.support_outlier_px) continue;
        const ViewObservation& own = seen[left_out];
        Eigen::Vector2d pixel;
        if (cameras[own.camera].Project(point.position, &pixel))
          residuals[own.camera].push_back(own.pixel - pixel);
      }
    }
  }
  return residuals;
}

}  // namespace tcap
