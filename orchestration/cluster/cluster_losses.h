#pragma once
/// @file Where a cluster run's frames were lost: per edge (frames it skipped, and why) and at
/// fusion (frame ids it never wrote, views missing per camera), and the run's verdict: a run
/// whose edges lost frames to overload is not OK (tcap cluster exits kExitFramesLost).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace tcap {

/// Exit status of `tcap cluster` when fusion finished but the edges lost frames to overload
/// (they fell behind their frame clock, or started after their first frames were due).
inline constexpr int kExitFramesLost = 4;

/// One edge's frames, from its run summary (the last instance's when it was restarted).
struct EdgeFrames {
  std::string name;
  int restarts = 0;
  int64_t offered = 0, published = 0, lost = 0;
  int64_t behind = 0, late_start = 0;  ///< of lost: skipped behind the clock, already due at start
  /// Of lost, what overload explains: behind, plus late_start unless the edge was restarted
  /// (a restarted edge rejoins the schedule by design; its frames lost are the crash's).
  int64_t overload = 0;
  /// The edge left no summary (stopped while it was still loading, or crashed out): all of
  /// the run's frames count as lost, to overload unless it was restarted.
  bool no_summary = false;
};

/// A cluster run's losses.
struct ClusterLosses {
  int64_t expected_frames = 0;  ///< the run's frame count (0: unknown)
  int64_t frames_written = 0;   ///< keypoints3d files of frames 0 .. expected_frames - 1
  int64_t fusion_frames_lost = 0;  ///< the (last) fusion instance's frame ids never assembled
  int64_t views_missing = 0;       ///< fusion: views its frames were assembled without
  std::vector<EdgeFrames> edges;
  int64_t overload_lost = 0;  ///< summed over the edges
  bool ok() const { return overload_lost == 0; }
};

/// Counts the files of frames 0 .. expected_frames - 1 in `keypoints_dir` (keypoints3d/).
int64_t CountWrittenFrames(const std::string& keypoints_dir, int64_t expected_frames);

/// The losses of a run from its summary.json object (WriteClusterSummary: "fusion" and
/// "nodes" with each node's "restarts" and "summary").
ClusterLosses CountClusterLosses(const nlohmann::json& summary, int64_t expected_frames, int64_t frames_written);

/// The losses as JSON (summary.json's "frames" object).
nlohmann::json LossesJson(const ClusterLosses& losses);

/// Prints the frames written, a row per edge that lost frames (or a line saying none did),
/// and the verdict: "frames: OK" or "frames: NOT OK: ... lost to overload".
void PrintClusterLosses(const ClusterLosses& losses, std::ostream& out);

}  // namespace tcap
