#include "common/skeleton/detections.h"

#include <fmt/format.h>

namespace tcap {

std::optional<std::string> DetectionsShapeError(const ViewDetections& d, const SkeletonLayout& layout) {
  if (static_cast<int>(d.candidates.size()) != layout.joint_count())
    return std::to_string(d.candidates.size()) + " candidate lists, but layout " + layout.name + " has " +
           std::to_string(layout.joint_count()) + " joints";
  if (static_cast<int>(d.pafs.size()) != layout.limb_count())
    return std::to_string(d.pafs.size()) + " PAF matrices, but layout " + layout.name + " has " +
           std::to_string(layout.limb_count()) + " PAF pairs";
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [a, b] = layout.limbs[k];
    const Eigen::MatrixXd& m = d.pafs[k];
    if (m.rows() != static_cast<Eigen::Index>(d.candidates[a].size()) ||
        m.cols() != static_cast<Eigen::Index>(d.candidates[b].size()))
      return "PAF " + std::to_string(k) + " (" + layout.joint_names[a] + "-" + layout.joint_names[b] + ") is " +
             std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + " but its joints have " +
             std::to_string(d.candidates[a].size()) + " and " + std::to_string(d.candidates[b].size()) +
             " candidates";
  }
  for (int j = 0; j < layout.joint_count(); ++j) {
    for (size_t c = 0; c < d.candidates[j].size(); ++c) {
      const size_t n = d.candidates[j][c].tau.size();
      if (n != 0 && n != d.tau_person_ids.size())
        return "candidate " + std::to_string(c) + " of " + layout.joint_names[j] + " has " + std::to_string(n) +
               " occupancy priors (tau) but the view names " + std::to_string(d.tau_person_ids.size()) + " persons";
    }
  }
  return std::nullopt;
}

std::optional<std::string> DetectionsValueError(const ViewDetections& d, const SkeletonLayout& layout) {
  const auto num = [](double v) { return fmt::format("{:g}", v); };
  for (int j = 0; j < layout.joint_count(); ++j) {
    for (size_t c = 0; c < d.candidates[j].size(); ++c) {
      const JointCandidate& cand = d.candidates[j][c];
      // Named only for a message: this runs on every sample and recorded view.
      const auto name = [&] { return "joint " + layout.joint_names[j] + " candidate " + std::to_string(c); };
      if (!cand.pixel.allFinite())
        return name() + " has pixel (" + num(cand.pixel.x()) + ", " + num(cand.pixel.y()) + "), not finite";
      if (!(cand.score >= 0.0 && cand.score <= kMaxDetectionScore))
        return name() + " has score " + num(cand.score) + ", outside [0, " + num(kMaxDetectionScore) + "]";
      for (float t : cand.tau)
        if (!(t >= 0.0f && t <= 1.0f)) return name() + " has tau " + num(t) + ", outside [0, 1]";
    }
  }
  for (int k = 0; k < layout.limb_count(); ++k) {
    const Eigen::MatrixXd& m = d.pafs[k];
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        if (!(m(r, c) >= 0.0 && m(r, c) <= kMaxDetectionScore))
          return "PAF " + std::to_string(k) + " (" + layout.joint_names[layout.limbs[k].first] + "-" +
                 layout.joint_names[layout.limbs[k].second] + ") entry (" + std::to_string(r) + ", " +
                 std::to_string(c) + ") is " + num(m(r, c)) + ", outside [0, " + num(kMaxDetectionScore) + "]";
  }
  return std::nullopt;
}

}  // namespace tcap
