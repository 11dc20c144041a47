#include "calibration/extrinsics/keypoint_tracks.h"

#include <algorithm>
#include <cstdlib>

namespace tcap {
namespace {

/// The one confident candidate of a joint, or nullptr when there is none or a rival.
const JointCandidate* Unambiguous(const std::vector<JointCandidate>& candidates, double min_score) {
  const JointCandidate* best = nullptr;
  int rivals = 0;
  for (const JointCandidate& c : candidates) {
    if (c.score >= 0.5 * min_score) ++rivals;
    if (c.score >= min_score && (!best || c.score > best->score)) best = &c;
  }
  return best && rivals == 1 ? best : nullptr;
}

/// True when some joint of the view has two candidates scoring at least half of min_score:
/// two people are in view, and a lone joint could be either's.
bool ShowsTwoPeople(const ViewDetections& view, double min_score) {
  for (const auto& candidates : view.candidates) {
    int count = 0;
    for (const JointCandidate& c : candidates) count += c.score >= 0.5 * min_score;
    if (count > 1) return true;
  }
  return false;
}

}  // namespace

std::vector<KeypointTrack> BuildKeypointTracks(const std::vector<std::vector<ViewDetections>>& streams,
                                               double min_score) {
  std::vector<KeypointTrack> tracks;
  if (streams.empty()) return tracks;
  size_t frames = streams[0].size();
  for (const auto& s : streams) frames = std::min(frames, s.size());
  for (size_t f = 0; f < frames; ++f) {
    const size_t joints = streams[0][f].candidates.size();
    for (size_t j = 0; j < joints; ++j) {
      KeypointTrack track{static_cast<int>(f), static_cast<int>(j), {}, {}};
      for (size_t c = 0; c < streams.size(); ++c) {
        if (j >= streams[c][f].candidates.size() || (getenv("TCAP_SP") && ShowsTwoPeople(streams[c][f], min_score))) continue;
        if (const JointCandidate* k = Unambiguous(streams[c][f].candidates[j], min_score)) {
          track.cameras.push_back(static_cast<int>(c));
          track.pixels.push_back(k->pixel);
        }
      }
      if (track.cameras.size() >= 2) tracks.push_back(std::move(track));
    }
  }
  return tracks;
}

}  // namespace tcap
