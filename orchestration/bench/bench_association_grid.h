#pragma once
/// @file `tcap bench association --synthetic`: association and tracking cost over a grid of
/// rig sizes (views) and crowd sizes (people) in the synthetic world, next to the number of
/// cross-view candidate pairs each frame offers (what matching has to look at).

#include <cstdint>
#include <ostream>
#include <vector>

#include "fusion/association/association_options.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Arguments of RunBenchAssociationGrid.
struct BenchAssociationGridArgs {
  std::vector<int> views = {4, 8, 16, 24, 32};        ///< camera counts, each in [2, 64]
  std::vector<int> people = {1, 2, 4, 8, 10, 16};     ///< person counts, each in [1, 16]
  int frames = 40;     ///< frames per cell; the first (births) is left out of the statistics
  uint64_t seed = 1;   ///< of the synthetic world
  AssociationOptions options;
};

/// Candidate pairs of one frame: over joints, the products of the candidate counts of every
/// pair of views (sum_j sum_{v<w} n_vj n_wj), the pairs cross-view matching could compare.
int64_t CrossViewCandidatePairs(const FrameDetections& frame);

/// One cell of the grid: per-frame milliseconds over frames 1.. on one thread.
struct GridCell {
  int views = 0, people = 0;
  double candidate_pairs = 0;  ///< per frame, mean
  /// Wall-clock medians of AssociationStats' stages and of their sum.
  double association_ms = 0, triangulation_ms = 0, tracking_ms = 0, total_ms = 0;
  /// The thread's CPU time per frame (FourDAssociator::Process whole): median and mean.
  double cpu_ms = 0, mean_cpu_ms = 0;
  double people_found = 0;  ///< people output per frame, mean (a sanity check of the cell)
};

/// Runs one cell. @throws std::invalid_argument for a world the options do not allow.
GridCell RunGridCell(int views, int people, const BenchAssociationGridArgs& args);

/// Runs every cell (views x people) and prints one row per cell: candidate pairs per frame,
/// the per-stage medians, the CPU time per frame and its cost per thousand candidate pairs.
/// Returns the exit code (2 for invalid arguments, reported to `err`).
int RunBenchAssociationGrid(const BenchAssociationGridArgs& args, std::ostream& out, std::ostream& err);

}  // namespace tcap
