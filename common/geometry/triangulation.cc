#include "common/geometry/triangulation.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {

void TriangulationOptions::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("TriangulationOptions: " + what); };
  if (min_views < 2) fail("min_views must be >= 2");
  if (!(outlier_threshold_px >= 0.0)) fail("outlier_threshold_px must be >= 0");
  if (refine_iterations < 0) fail("refine_iterations must be >= 0");
}

namespace {

/// An observation in undistorted pixels with its camera's projection matrix.
struct IdealObservation {
  const Eigen::Matrix<double, 3, 4>* P;
  Eigen::Vector2d pixel;
  double weight;
};

/// Adds observation `o`'s two DLT rows (normalised, weighted) to AtA.
void AddDltRows(const IdealObservation& o, Eigen::Matrix4d* AtA) {
  const auto& P = *o.P;
  for (int r = 0; r < 2; ++r) {
    Eigen::Matrix<double, 1, 4> row = o.pixel[r] * P.row(2) - P.row(r);
    const double n = row.norm();
    if (n < 1e-12) continue;
    row *= o.weight / n;
    *AtA += row.transpose() * row;
  }
}

/// The point minimising the DLT system AtA (its eigenvector of the smallest eigenvalue).
bool SolveNormalEquations(const Eigen::Matrix4d& AtA, Eigen::Vector3d* X) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(AtA);
  const Eigen::Vector4d h = eig.eigenvectors().col(0);
  if (std::abs(h[3]) < 1e-12) return false;
  *X = h.head<3>() / h[3];
  return X->allFinite();
}

bool SolveDlt(const std::vector<IdealObservation>& obs, const std::vector<int>& use, Eigen::Vector3d* X) {
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  for (int i : use) AddDltRows(obs[i], &AtA);
  return SolveNormalEquations(AtA, X);
}

/// The two-view proposal of the consensus, without building an index list per pair.
bool SolvePair(const IdealObservation& a, const IdealObservation& b, Eigen::Vector3d* X) {
  Eigen::Matrix4d AtA = Eigen::Matrix4d::Zero();
  AddDltRows(a, &AtA);
  AddDltRows(b, &AtA);
  return SolveNormalEquations(AtA, X);
}

double ReprojectionError(const IdealObservation& o, const Eigen::Vector3d& X) {
  const Eigen::Vector3d p = *o.P * X.homogeneous();
  if (p.z() <= 1e-6) return 1e9;
  return (p.head<2>() / p.z() - o.pixel).norm();
}

void Refine(const std::vector<IdealObservation>& obs, const std::vector<int>& use, int iterations, Eigen::Vector3d* X) {
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (int i : use) {
      const auto& P = *obs[i].P;
      const Eigen::Vector3d p = P * X->homogeneous();
      if (p.z() <= 1e-6) return;
      const double iz = 1.0 / p.z();
      const Eigen::Vector2d r = p.head<2>() * iz - obs[i].pixel;
      Eigen::Matrix<double, 2, 3> J;
      for (int c = 0; c < 3; ++c) {
        J(0, c) = (P(0, c) - p.x() * iz * P(2, c)) * iz;
        J(1, c) = (P(1, c) - p.y() * iz * P(2, c)) * iz;
      }
      const double w2 = obs[i].weight * obs[i].weight;
      JtJ += w2 * J.transpose() * J;
      Jtr += w2 * J.transpose() * r;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) return;
    *X += step;
    if (step.squaredNorm() < 1e-12) return;
  }
}

// Consensus over view pairs: every pair proposes a point; the first proposal whose inliers
// carry the most weight wins (ties keep the earlier pair). Two exact shortcuts keep this
// from costing O(views^3) per point: a proposal that makes every view an inlier cannot be
// beaten (the search stops), and a proposal's inlier count stops as soon as the weight
// still to come cannot lift it above the best so far (it could not win anyway).
std::vector<int> ConsensusInliers(const std::vector<IdealObservation>& obs, const std::vector<int>& use,
                                  double threshold, int min_views) {
  double total = 0;  // summed in `use` order, as `support` is: all inliers give exactly this
  for (int i : use) total += obs[i].weight;
  // The weight after position k of `use`, for the bound.
  std::vector<double> after(use.size() + 1, 0.0);
  for (size_t k = use.size(); k-- > 0;) after[k] = after[k + 1] + obs[use[k]].weight;
  const double slack = 1e-9 * (1.0 + total);  // rounding of the bound's own sums
  double best_support = -1;
  std::vector<int> best_inliers, inliers;
  for (size_t a = 0; a < use.size(); ++a) {
    for (size_t b = a + 1; b < use.size(); ++b) {
      Eigen::Vector3d X;
      if (!SolvePair(obs[use[a]], obs[use[b]], &X)) continue;
      double support = 0;
      inliers.clear();
      bool hopeless = false;
      for (size_t k = 0; k < use.size(); ++k) {
        if (support + after[k] + slack < best_support) {
          hopeless = true;
          break;
        }
        const int i = use[k];
        if (ReprojectionError(obs[i], X) < threshold) {
          support += obs[i].weight;
          inliers.push_back(i);
        }
      }
      if (hopeless || !(support > best_support) || static_cast<int>(inliers.size()) < min_views) continue;
      best_support = support;
      best_inliers = inliers;
      if (inliers.size() == use.size()) return best_inliers;  // every view agrees: unbeatable
    }
  }
  return best_inliers;
}

}  // namespace

TriangulatedPoint Triangulate(const std::vector<Camera>& cameras, const std::vector<ViewObservation>& observations,
                              const TriangulationOptions& options) {
  options.Validate();
  TriangulatedPoint result;
  const int n = static_cast<int>(observations.size());
  result.inlier.assign(n, false);
  std::vector<IdealObservation> obs;
  obs.reserve(n);
  for (const auto& o : observations) {
    if (o.camera < 0 || o.camera >= static_cast<int>(cameras.size()))
      throw std::out_of_range("Triangulate: observation camera index " + std::to_string(o.camera) + " out of range");
    const Camera& cam = cameras[o.camera];
    obs.push_back({&cam.projection(), cam.Undistort(o.pixel), std::max(0.0, o.weight)});
  }
  std::vector<int> use;
  for (int i = 0; i < n; ++i)
    if (obs[i].weight > 0) use.push_back(i);
  if (static_cast<int>(use.size()) < options.min_views) return result;

  const bool robust = options.outlier_threshold_px > 0 && use.size() > 2;
  const double threshold = options.outlier_threshold_px > 0 ? options.outlier_threshold_px : 30.0;
  if (robust) {
    use = ConsensusInliers(obs, use, threshold, options.min_views);
    if (use.empty()) return result;
  }

  Eigen::Vector3d X;
  if (!SolveDlt(obs, use, &X)) return result;
  Refine(obs, use, options.refine_iterations, &X);
  if (robust) {  // the refined point may shed a marginal inlier
    std::vector<int> kept;
    for (int i : use)
      if (ReprojectionError(obs[i], X) < threshold) kept.push_back(i);
    if (static_cast<int>(kept.size()) < options.min_views) return result;
    if (kept.size() != use.size()) {
      use = std::move(kept);
      if (!SolveDlt(obs, use, &X)) return result;
      Refine(obs, use, options.refine_iterations, &X);
    }
  }
  double weight_sum = 0, error_sum = 0;
  for (int i : use) {
    if (cameras[observations[i].camera].Depth(X) <= 0) return result;
    weight_sum += obs[i].weight;
    error_sum += obs[i].weight * ReprojectionError(obs[i], X);
  }
  result.valid = true;
  result.position = X;
  result.inlier_count = static_cast<int>(use.size());
  for (int i : use) result.inlier[i] = true;
  result.reprojection_error_px = weight_sum > 0 ? error_sum / weight_sum : 0.0;
  const double mean_weight = std::min(1.0, weight_sum / result.inlier_count);
  const double view_factor = std::min(1.0, (result.inlier_count - 1) / 2.0);
  const double error_factor = std::max(0.0, 1.0 - result.reprojection_error_px / threshold);
  result.quality = mean_weight * view_factor * error_factor;
  return result;
}

}  // namespace tcap
