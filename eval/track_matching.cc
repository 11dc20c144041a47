#include "eval/track_matching.h"

#include "common/skeleton/body25.h"
#include "eval/hungarian.h"

namespace tcap {

std::vector<int> MatchTracksToTruth(const std::vector<Skeleton3D>& skeletons,
                                    const std::vector<Eigen::Matrix3Xd>& true_body25, double max_distance_m) {
  using body25::kMidHip;
  constexpr double kUnseen = 1e3;  // m: a cost no real match has
  Eigen::MatrixXd cost(skeletons.size(), true_body25.size());
  for (size_t s = 0; s < skeletons.size(); ++s) {
    for (size_t p = 0; p < true_body25.size(); ++p) {
      const bool seen = skeletons[s].joints(3, kMidHip) > 0;
      cost(s, p) = seen ? (skeletons[s].joints.col(kMidHip).head<3>() - true_body25[p].col(kMidHip)).norm() : kUnseen;
    }
  }
  std::vector<int> match = SolveAssignment(cost);
  for (size_t s = 0; s < match.size(); ++s) {
    if (match[s] >= 0 && cost(s, match[s]) > max_distance_m) match[s] = -1;
  }
  return match;
}

}  // namespace tcap
