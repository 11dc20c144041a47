#include "edge/bootstrap/local_association.h"

#include <algorithm>
#include <stdexcept>

namespace tcap {
namespace {

/// One admissible (person, candidate) pairing of a joint.
struct Pairing {
  double distance = 0;
  int person = 0;
  int candidate = 0;
};

}  // namespace

std::vector<PersonInView> AssociateInView(const Camera& camera, const std::vector<Skeleton3D>& skeletons,
                                          const ViewDetections& detections, double max_pixels) {
  if (!(max_pixels > 0)) throw std::invalid_argument("AssociateInView: max_pixels must be > 0");
  const int joints = skeletons.empty() ? 0 : static_cast<int>(skeletons.front().joints.cols());
  std::vector<PersonInView> people;
  people.reserve(skeletons.size());
  for (const Skeleton3D& s : skeletons) {
    if (s.joints.cols() != joints || s.joints.rows() != 4)
      throw std::invalid_argument("AssociateInView: every skeleton must be 4 x " + std::to_string(joints));
    people.push_back({s.id, s.joints, Eigen::Matrix3Xd::Zero(3, joints)});
  }
  const int with_candidates = std::min(joints, static_cast<int>(detections.candidates.size()));
  std::vector<Pairing> pairings;
  for (int j = 0; j < with_candidates; ++j) {
    const std::vector<JointCandidate>& candidates = detections.candidates[j];
    if (candidates.empty()) continue;
    pairings.clear();
    for (int p = 0; p < static_cast<int>(people.size()); ++p) {
      const Eigen::Vector4d joint = people[p].joints.col(j);
      if (!(joint(3) > 0)) continue;
      Eigen::Vector2d pixel;
      if (camera.Depth(joint.head<3>()) <= 0 || !camera.Project(joint.head<3>(), &pixel)) continue;
      for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
        const double d = (candidates[c].pixel - pixel).norm();
        if (d <= max_pixels) pairings.push_back({d, p, c});
      }
    }
    // Closest first; ties broken by person then candidate so the result is deterministic.
    std::sort(pairings.begin(), pairings.end(), [](const Pairing& a, const Pairing& b) {
      if (a.distance != b.distance) return a.distance < b.distance;
      if (a.person != b.person) return a.person < b.person;
      return a.candidate < b.candidate;
    });
    std::vector<bool> person_done(people.size(), false), candidate_taken(candidates.size(), false);
    for (const Pairing& pair : pairings) {
      if (person_done[pair.person] || candidate_taken[pair.candidate]) continue;
      person_done[pair.person] = true;
      candidate_taken[pair.candidate] = true;
      const JointCandidate& c = candidates[pair.candidate];
      people[pair.person].associated.col(j) << c.pixel, c.score;
    }
  }
  return people;
}

}  // namespace tcap
