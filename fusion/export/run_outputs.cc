#include "fusion/export/run_outputs.h"

#include <cctype>
#include <filesystem>

#include "common/io/io_error.h"
#include "common/io/keypoints3d_io.h"

namespace tcap::exporter {
namespace {

namespace fs = std::filesystem;

/// The frame numbers and paths of the `<6 digits>.json` files in `folder` (none when it is missing).
std::map<int, std::string> FrameFiles(const fs::path& folder) {
  std::map<int, std::string> files;
  if (!fs::is_directory(folder)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != 11 || entry.path().extension() != ".json") continue;
    bool digits = true;
    for (int i = 0; i < 6; ++i) digits = digits && std::isdigit(static_cast<unsigned char>(name[i]));
    if (digits) files.emplace(std::stoi(name.substr(0, 6)), entry.path().string());
  }
  return files;
}

/// The person `id`'s frame `frame` in `tracks`, growing its track to reach it (frames are
/// visited in increasing order per folder, but the two folders may start at other frames).
PersonFrame& Frame(std::map<int, PersonTrack>* tracks, int id, int frame) {
  auto [it, added] = tracks->try_emplace(id);
  PersonTrack& track = it->second;
  if (added) {
    track.id = id;
    track.first_frame = frame;
  }
  if (frame < track.first_frame) {
    track.frames.insert(track.frames.begin(), track.first_frame - frame, PersonFrame{});
    track.first_frame = frame;
  }
  if (frame > track.last_frame()) track.frames.resize(frame - track.first_frame + 1);
  return track.frames[frame - track.first_frame];
}

}  // namespace

std::map<int, PersonTrack> ReadPersonTracks(const std::string& run_dir) {
  if (!fs::is_directory(run_dir))
    throw IoError(run_dir + ": no such run folder (give the --out folder of tcap process, replay or cluster)");
  const fs::path skeletons = fs::path(run_dir) / "keypoints3d", fits = fs::path(run_dir) / "smpl";
  if (!fs::is_directory(skeletons) && !fs::is_directory(fits))
    throw IoError(run_dir + ": neither keypoints3d/ nor smpl/ is there: not the output folder of a run");
  std::map<int, PersonTrack> tracks;
  for (const auto& [frame, path] : FrameFiles(skeletons))
    for (Skeleton3D& s : ReadKeypoints3D(path)) Frame(&tracks, s.id, frame).skeleton = std::move(s);
  for (const auto& [frame, path] : FrameFiles(fits))
    for (FittedPerson& p : ReadSmplFrame(path)) Frame(&tracks, p.id, frame).fit = std::move(p);
  return tracks;
}

}  // namespace tcap::exporter
