#include "calibration/sync/frame_offsets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/geometry/ray.h"

namespace tcap {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Rays of the confident keypoints: [frame][joint][keypoint].
using StreamRays = std::vector<std::vector<std::vector<Ray>>>;

StreamRays ConfidentRays(const Camera& camera, const std::vector<ViewDetections>& stream, double min_score) {
  StreamRays rays(stream.size());
  for (size_t k = 0; k < stream.size(); ++k) {
    rays[k].resize(stream[k].candidates.size());
    for (size_t j = 0; j < stream[k].candidates.size(); ++j)
      for (const JointCandidate& c : stream[k].candidates[j])
        if (c.score >= min_score) rays[k][j].push_back(camera.BackProject(c.pixel));
  }
  return rays;
}

/// Agreement of two cameras at one relative shift: summed truncated distances and count.
struct ShiftCost {
  double sum = 0.0;
  int pairs = 0;
};

/// Costs of camera b's frame k + s against camera a's frame k, for s in [-range, range]
/// (index s + range).
std::vector<ShiftCost> PairCosts(const StreamRays& a, const StreamRays& b, int range, double truncate) {
  std::vector<ShiftCost> costs(2 * range + 1);
  for (int s = -range; s <= range; ++s) {
    ShiftCost& cost = costs[s + range];
    for (int k = std::max(0, -s); k < static_cast<int>(a.size()) && k + s < static_cast<int>(b.size()); ++k) {
      const auto& joints_a = a[k];
      const auto& joints_b = b[k + s];
      for (size_t j = 0; j < joints_a.size() && j < joints_b.size(); ++j) {
        if (joints_b[j].empty()) continue;
        for (const Ray& ray : joints_a[j]) {
          double nearest = truncate;
          for (const Ray& other : joints_b[j]) nearest = std::min(nearest, RayRayDistance(ray, other));
          cost.sum += nearest;
          ++cost.pairs;
        }
      }
    }
  }
  return costs;
}

/// The pairwise costs of a whole rig, for shifts in [-range, range].
class RigCosts {
 public:
  RigCosts(const std::vector<StreamRays>& rays, int range, const FrameOffsetOptions& options)
      : n_(static_cast<int>(rays.size())), range_(range), min_pairs_(options.min_pairs), costs_(n_ * n_) {
    for (int a = 0; a < n_; ++a)
      for (int b = a + 1; b < n_; ++b) costs_[a * n_ + b] = PairCosts(rays[a], rays[b], range, options.truncate_distance);
  }

  /// Cost terms of camera c's frames against camera r's at shift s = offset_c - offset_r;
  /// false when the shift is out of range or the pair shares too few keypoints there.
  bool Term(int r, int c, int s, ShiftCost* term) const {
    if (s < -range_ || s > range_ || r == c) return false;
    const ShiftCost& cost = r < c ? costs_[r * n_ + c][s + range_] : costs_[c * n_ + r][-s + range_];
    if (cost.pairs < min_pairs_) return false;
    *term = cost;
    return true;
  }

  /// Mean cost of camera c at `offset` against every other camera at `offsets` (+inf when
  /// no pair has enough keypoints there).
  double CameraCost(int c, int offset, const std::vector<int>& offsets) const {
    ShiftCost total, term;
    for (int r = 0; r < n_; ++r) {
      if (!Term(r, c, offset - offsets[r], &term)) continue;
      total.sum += term.sum;
      total.pairs += term.pairs;
    }
    return total.pairs > 0 ? total.sum / total.pairs : kInfinity;
  }

  /// Other cameras sharing enough keypoints with c at some shift.
  int Overlapping(int c) const {
    int count = 0;
    ShiftCost term;
    for (int r = 0; r < n_; ++r) {
      bool any = false;
      for (int s = -range_; s <= range_ && !any; ++s) any = Term(r, c, s, &term);
      count += any;
    }
    return count;
  }

 private:
  int n_, range_, min_pairs_;
  std::vector<std::vector<ShiftCost>> costs_;  ///< [a * n + b], a < b
};

/// The offset in [-max_offset, max_offset] minimising camera c's cost (keeps `current` on
/// ties and where every offset is +inf).
int BestOffset(const RigCosts& costs, int c, int current, const std::vector<int>& offsets, int max_offset) {
  int best = current;
  double best_cost = costs.CameraCost(c, current, offsets);
  for (int o = -max_offset; o <= max_offset; ++o) {
    const double cost = costs.CameraCost(c, o, offsets);
    if (cost < best_cost) best = o, best_cost = cost;
  }
  return best;
}

/// Offsets relative to camera 0: each camera first against camera 0 alone, then coordinate
/// descent on the cost against all cameras until no offset changes.
std::vector<int> RelativeOffsets(const RigCosts& costs, int n, int max_offset) {
  std::vector<int> offsets(n, 0);
  for (int c = 1; c < n; ++c) {
    // Against camera 0 only: the others are not placed yet.
    double best_cost = kInfinity;
    ShiftCost term;
    for (int o = -max_offset; o <= max_offset; ++o) {
      if (!costs.Term(0, c, o, &term)) continue;
      const double cost = term.sum / term.pairs;
      if (cost < best_cost) offsets[c] = o, best_cost = cost;
    }
  }
  for (int round = 0; round < 4 * n; ++round) {
    bool changed = false;
    for (int c = 1; c < n; ++c) {
      const int best = BestOffset(costs, c, offsets[c], offsets, max_offset);
      changed |= best != offsets[c];
      offsets[c] = best;
    }
    if (!changed) break;
  }
  return offsets;
}

/// How far the chosen offset stands out of camera c's cost curve over [-max_offset,
/// max_offset]: 1 when it is the curve's only local minimum (a clean V), else (other - best)
/// / (highest - best) with `other` the lowest other local minimum at least 2 frames away;
/// 0 when the camera shares too few keypoints with the others.
double Confidence(const RigCosts& costs, int c, const std::vector<int>& offsets, int max_offset) {
  std::vector<double> curve;
  for (int o = -max_offset; o <= max_offset; ++o) curve.push_back(costs.CameraCost(c, o, offsets));
  const int chosen = offsets[c] + max_offset;
  const double best = curve[chosen];
  if (!std::isfinite(best)) return 0.0;
  double highest = best, other = kInfinity;
  const int size = static_cast<int>(curve.size());
  for (int i = 0; i < size; ++i) {
    if (!std::isfinite(curve[i])) continue;
    highest = std::max(highest, curve[i]);
    const bool local_minimum = (i == 0 || curve[i] <= curve[i - 1]) && (i == size - 1 || curve[i] <= curve[i + 1]);
    if (local_minimum && std::abs(i - chosen) >= 2) other = std::min(other, curve[i]);
  }
  if (!std::isfinite(other)) return 1.0;
  if (highest <= best) return 0.0;
  return std::clamp((other - best) / (highest - best), 0.0, 1.0);
}

}  // namespace

void FrameOffsetOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("FrameOffsetOptions: ") + what);
  };
  require(max_offset >= 0, "max_offset must be >= 0 (frames)");
  require(min_score >= 0, "min_score must be >= 0");
  require(truncate_distance > 0, "truncate_distance must be > 0 (metres)");
  require(min_pairs >= 1, "min_pairs must be >= 1");
}

FrameOffsets EstimateFrameOffsets(const std::vector<Camera>& cameras,
                                  const std::vector<std::vector<ViewDetections>>& streams,
                                  const FrameOffsetOptions& options) {
  options.Validate();
  const int n = static_cast<int>(cameras.size());
  if (n < 2) throw std::invalid_argument("EstimateFrameOffsets: synchronising needs at least 2 cameras");
  if (streams.size() != cameras.size())
    throw std::invalid_argument("EstimateFrameOffsets: " + std::to_string(streams.size()) + " detection streams for " +
                                std::to_string(n) + " cameras");
  std::vector<StreamRays> rays;
  for (int c = 0; c < n; ++c) rays.push_back(ConfidentRays(cameras[c], streams[c], options.min_score));
  // Camera offsets lie in [-max_offset, max_offset] of camera 0, so two differ by up to twice that.
  const RigCosts costs(rays, 2 * options.max_offset, options);
  std::vector<int> relative = RelativeOffsets(costs, n, options.max_offset);

  FrameOffsets result;
  const int lowest = *std::min_element(relative.begin(), relative.end());
  for (int c = 0; c < n; ++c) {
    result.offsets.push_back(relative[c] - lowest);
    result.confidence.push_back(Confidence(costs, c, relative, options.max_offset));
    result.cost.push_back(costs.CameraCost(c, relative[c], relative));
    result.overlapping_cameras.push_back(costs.Overlapping(c));
  }
  return result;
}

}  // namespace tcap
