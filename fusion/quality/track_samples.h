#pragma once
/// @file The frames of each track id of a run, the unit the per-person statistics of the
/// quality report work on.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "fusion/quality/quality_report.h"

namespace tcap::quality {

/// One track id over a run: the frames it exists in and its joints there.
struct TrackSamples {
  int id = -1;
  /// Frame ids, increasing.
  std::vector<std::int64_t> frame_ids;
  /// joints[i]: the person's 4 x J joints (x, y, z, confidence) at frame_ids[i]; points
  /// into the inputs, which must outlive the samples.
  std::vector<const Eigen::Matrix4Xd*> joints;
  /// frame_index[i]: index in QualityInputs::frames of frame_ids[i].
  std::vector<std::size_t> frame_index;
};

/// The tracks of `inputs`, by increasing id.
std::vector<TrackSamples> CollectTracks(const QualityInputs& inputs);

/// Maximal runs of consecutive values of increasing `frame_ids`, [first, last] inclusive.
std::vector<std::pair<std::int64_t, std::int64_t>> ConsecutiveRuns(const std::vector<std::int64_t>& frame_ids);

/// Whether joint j is estimated (confidence > 0) in `joints`.
inline bool Estimated(const Eigen::Matrix4Xd& joints, int j) { return joints(3, j) > 0.0; }

}  // namespace tcap::quality
