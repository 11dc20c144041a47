#include "fusion/quality/reprojection_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fusion/quality/sample_statistics.h"

namespace tcap::quality {
namespace {

/// Errors gathered for one camera x joint cell before they become ErrorStats.
struct Cell {
  std::size_t projected = 0;
  std::vector<double> errors;
};

ErrorStats Summarise(const Cell& cell) {
  ErrorStats s;
  s.projected = cell.projected;
  s.matched = cell.errors.size();
  s.median_px = Median(cell.errors);
  s.p90_px = Quantile(cell.errors, 0.9);
  return s;
}

Cell Merge(const std::vector<const Cell*>& cells) {
  Cell merged;
  for (const Cell* c : cells) {
    merged.projected += c->projected;
    merged.errors.insert(merged.errors.end(), c->errors.begin(), c->errors.end());
  }
  return merged;
}

/// Adds person-joint errors of one view and joint to `cell`: the matched candidates' distances.
void AddErrors(const std::vector<ProjectedPerson>& people, const std::vector<JointCandidate>& candidates, int j,
               const QualityOptions& options, Cell* cell) {
  const std::vector<int> match = MatchJointCandidates(people, candidates, j, options);
  for (std::size_t k = 0; k < people.size(); ++k) {
    if (!people[k].in_image[j]) continue;
    ++cell->projected;
    if (match[k] >= 0) cell->errors.push_back((candidates[match[k]].pixel - people[k].pixels[j]).norm());
  }
}

}  // namespace

double MatchGatePx(const std::vector<Eigen::Vector2d>& projected, const QualityOptions& options) {
  if (projected.size() < 2) return options.gate_min_px;
  Eigen::Vector2d lo = projected.front(), hi = projected.front();
  for (const Eigen::Vector2d& p : projected) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return std::max(options.gate_min_px, options.gate_fraction * (hi - lo).norm());
}

ProjectedPerson ProjectPerson(const Camera& camera, const Skeleton3D& person, const QualityOptions& options) {
  const int joints = static_cast<int>(person.joints.cols());
  ProjectedPerson p;
  p.pixels.assign(joints, Eigen::Vector2d::Zero());
  p.in_image.assign(joints, false);
  std::vector<Eigen::Vector2d> visible;
  for (int j = 0; j < joints; ++j) {
    if (!(person.joints(3, j) > 0.0)) continue;
    Eigen::Vector2d pixel;
    if (!camera.Project(person.joints.col(j).head<3>(), &pixel)) continue;
    p.pixels[j] = pixel;
    p.in_image[j] = camera.InImage(pixel);
    visible.push_back(pixel);  // off-image joints still tell the person's size
  }
  p.gate_px = MatchGatePx(visible, options);
  return p;
}

std::vector<int> MatchJointCandidates(const std::vector<ProjectedPerson>& people,
                                      const std::vector<JointCandidate>& candidates, int j,
                                      const QualityOptions& options) {
  struct Pair {
    double distance;
    std::size_t person, candidate;
  };
  std::vector<Pair> pairs;
  for (std::size_t k = 0; k < people.size(); ++k) {
    if (!people[k].in_image[j]) continue;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (!(candidates[c].score > options.min_candidate_score)) continue;
      const double d = (candidates[c].pixel - people[k].pixels[j]).norm();
      if (d <= people[k].gate_px) pairs.push_back({d, k, c});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<int> match(people.size(), -1);
  std::vector<bool> candidate_taken(candidates.size(), false);
  for (const Pair& pair : pairs) {
    if (match[pair.person] >= 0 || candidate_taken[pair.candidate]) continue;
    match[pair.person] = static_cast<int>(pair.candidate);
    candidate_taken[pair.candidate] = true;
  }
  return match;
}

ReprojectionReport ComputeReprojection(const QualityInputs& inputs, const QualityOptions& options) {
  const int joints = inputs.layout.joint_count();
  const std::size_t cameras = inputs.cameras.size();
  std::vector<std::vector<Cell>> cells(cameras, std::vector<Cell>(joints));
  for (const QualityFrame& frame : inputs.frames) {
    if (frame.views.empty() || frame.people.empty()) continue;
    for (std::size_t v = 0; v < cameras; ++v) {
      std::vector<ProjectedPerson> people;
      for (const Skeleton3D& person : frame.people) people.push_back(ProjectPerson(inputs.cameras[v], person, options));
      for (int j = 0; j < joints; ++j) AddErrors(people, frame.views[v].candidates[j], j, options, &cells[v][j]);
    }
  }
  ReprojectionReport report;
  std::vector<const Cell*> everything;
  std::vector<std::vector<const Cell*>> by_joint(joints);
  for (std::size_t v = 0; v < cameras; ++v) {
    CameraReprojection camera;
    camera.camera = inputs.cameras[v].name();
    std::vector<const Cell*> of_camera;
    for (int j = 0; j < joints; ++j) {
      camera.joints.push_back(Summarise(cells[v][j]));
      of_camera.push_back(&cells[v][j]);
      by_joint[j].push_back(&cells[v][j]);
      everything.push_back(&cells[v][j]);
    }
    camera.all = Summarise(Merge(of_camera));
    report.cameras.push_back(std::move(camera));
  }
  for (int j = 0; j < joints; ++j) report.joints.push_back(Summarise(Merge(by_joint[j])));
  report.all = Summarise(Merge(everything));
  return report;
}

}  // namespace tcap::quality
