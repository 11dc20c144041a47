// `tcap calibrate extrinsics --board` (declared in calibrate_command.h): the board found in
// every camera's photo or video frame of each capture, then CalibrateExtrinsicsFromBoard.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <stdexcept>

#include "calibration/extrinsics/extrinsics_from_board.h"
#include "common/io/io_error.h"
#include "orchestration/cli/calibrate_command.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

/// About this many frames are sampled from the videos when --every is not given.
constexpr int kVideoSamples = 100;

/// Captures from <images>/<camera>/<name>.<ext>: one per file name found in any camera's
/// folder; a camera without that file did not see it.
std::vector<BoardCapture> PhotoCaptures(const std::string& images, const std::vector<Camera>& cameras,
                                        const BoardSpec& board, std::vector<std::string>* names, std::ostream& out) {
  std::vector<std::map<std::string, fs::path>> files(cameras.size());
  std::set<std::string> stems;
  for (size_t c = 0; c < cameras.size(); ++c) {
    const fs::path folder = fs::path(images) / cameras[c].name();
    if (!fs::is_directory(folder))
      throw IoError(folder.string() + ": no folder of camera \"" + cameras[c].name() +
                    "\"'s board photos (expected <images>/<camera name>/, one per camera of the calibration)");
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.is_regular_file() && detail::IsPhoto(entry.path().string())) {
        files[c][entry.path().stem().string()] = entry.path();
        stems.insert(entry.path().stem().string());
      }
  }
  std::vector<BoardCapture> captures;
  for (const std::string& stem : stems) {
    BoardCapture capture(cameras.size());
    for (size_t c = 0; c < cameras.size(); ++c) {
      const auto it = files[c].find(stem);
      if (it == files[c].end()) continue;
      const cv::Mat image = cv::imread(it->second.string(), cv::IMREAD_GRAYSCALE);
      if (image.empty()) throw IoError(it->second.string() + ": cannot be read as an image");
      capture[c] = FindBoard(image, board);
    }
    captures.push_back(capture);
    names->push_back(stem);
    out << fmt::format("\r  capture {}/{}", captures.size(), stems.size()) << std::flush;
  }
  out << "\n";
  return captures;
}

/// The video of camera `name` in `folder`: <name>.<any extension>.
fs::path VideoOf(const std::string& folder, const std::string& name) {
  if (fs::is_directory(folder))
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().stem() == name && !detail::IsPhoto(entry.path().string()))
        return entry.path();
  throw IoError(folder + ": no video of camera \"" + name + "\" (expected <videos>/" + name + ".mp4 or another extension)");
}

/// Captures from synchronised videos <videos>/<camera>.<ext>, read in lockstep: every Nth
/// frame, up to the shortest video's end.
std::vector<BoardCapture> VideoCaptures(const std::string& videos, int every, const std::vector<Camera>& cameras,
                                        const BoardSpec& board, std::vector<std::string>* names, std::ostream& out) {
  std::vector<std::unique_ptr<cv::VideoCapture>> readers;
  int frames = 0;
  for (const Camera& camera : cameras) {
    const fs::path path = VideoOf(videos, camera.name());
    readers.push_back(std::make_unique<cv::VideoCapture>(path.string()));
    if (!readers.back()->isOpened()) throw IoError(path.string() + ": cannot be opened as a video");
    const int count = static_cast<int>(readers.back()->get(cv::CAP_PROP_FRAME_COUNT));
    frames = readers.size() == 1 ? count : std::min(frames, count);
  }
  const int step = every > 0 ? every : std::max(1, frames / kVideoSamples);
  std::vector<BoardCapture> captures;
  cv::Mat image;
  for (int f = 0;; ++f) {
    BoardCapture capture(cameras.size());
    bool all_read = true;
    for (size_t c = 0; c < cameras.size(); ++c) {
      if (!readers[c]->read(image)) all_read = false;
      else if (f % step == 0) capture[c] = FindBoard(image, board);
    }
    if (!all_read) break;
    if (f % step != 0) continue;
    captures.push_back(capture);
    names->push_back(fmt::format("frame {}", f));
    out << fmt::format("\r  frame {}/{}", f + 1, frames) << std::flush;
  }
  out << "\n";
  if (captures.empty()) throw IoError(videos + ": no frame could be decoded from every camera's video");
  return captures;
}

void PrintBoardRig(const BoardExtrinsics& r, const std::vector<std::string>& names, std::ostream& out) {
  out << fmt::format("{:<12} {:>9} {:>7} {:>9} {:>8} {:>9} {:>14}\n", "camera", "rms (px)", "views", "left out",
                     "corners", "rejected", "chained from");
  for (size_t c = 0; c < r.cameras.size(); ++c) {
    const std::string from = r.parent[c] < 0 ? "(reference)"
                                             : fmt::format("{} ({})", r.cameras[r.parent[c]].name(), r.support[c]);
    out << fmt::format("{:<12} {:>9.2f} {:>7} {:>9} {:>8} {:>9} {:>14}\n", r.cameras[c].name(), r.rms_px[c],
                       r.views[c], r.rejected_views[c], r.observations[c], r.rejected[c], from);
  }
  out << fmt::format(
      "{} captures seen by 2+ cameras; world: the board in capture \"{}\", origin at its first corner, z out of its "
      "face (metres)\n",
      r.captures, names[r.world_capture]);
}

}  // namespace

std::vector<Camera> detail::PoseRigFromBoard(const CalibrateExtrinsicsArgs& args, const std::vector<Camera>& intrinsics,
                                             std::ostream& out) {
  if (args.images.empty() == args.videos.empty()) throw std::invalid_argument("with --board give either --images or --videos");
  const BoardSpec board = ParseBoardSpec(args.board);
  out << fmt::format("tcap calibrate extrinsics: {} cameras from {} in {}\n", intrinsics.size(), board.ToString(),
                     args.images.empty() ? args.videos : args.images);
  std::vector<std::string> names;
  const std::vector<BoardCapture> captures =
      args.images.empty() ? VideoCaptures(args.videos, args.every, intrinsics, board, &names, out)
                          : PhotoCaptures(args.images, intrinsics, board, &names, out);
  BoardExtrinsicsOptions options;
  options.refine_focal = args.refine_focal;
  const BoardExtrinsics result = CalibrateExtrinsicsFromBoard(intrinsics, captures, board, options);
  PrintBoardRig(result, names, out);
  return result.cameras;
}

}  // namespace tcap
