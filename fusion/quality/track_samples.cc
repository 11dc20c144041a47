#include "fusion/quality/track_samples.h"

#include <map>

namespace tcap::quality {

std::vector<TrackSamples> CollectTracks(const QualityInputs& inputs) {
  std::map<int, TrackSamples> tracks;
  for (std::size_t f = 0; f < inputs.frames.size(); ++f) {
    const QualityFrame& frame = inputs.frames[f];
    for (const Skeleton3D& person : frame.people) {
      TrackSamples& track = tracks[person.id];
      track.id = person.id;
      track.frame_ids.push_back(frame.frame_id);
      track.joints.push_back(&person.joints);
      track.frame_index.push_back(f);
    }
  }
  std::vector<TrackSamples> out;
  for (auto& [id, track] : tracks) out.push_back(std::move(track));
  return out;
}

std::vector<std::pair<std::int64_t, std::int64_t>> ConsecutiveRuns(const std::vector<std::int64_t>& frame_ids) {
  std::vector<std::pair<std::int64_t, std::int64_t>> runs;
  for (std::int64_t f : frame_ids) {
    if (!runs.empty() && runs.back().second + 1 == f) runs.back().second = f;
    else runs.emplace_back(f, f);
  }
  return runs;
}

}  // namespace tcap::quality
