// `tcap calibrate intrinsics` (declared in calibrate_command.h): the board found in every
// photo or sampled video frame, then CalibrateIntrinsics.
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <set>
#include <vector>

#include "calibration/intrinsics/intrinsic_calibration.h"
#include "common/io/calibration_io.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "orchestration/cli/calibrate_command.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

/// About this many frames are sampled from a video when --every is not given.
constexpr int kVideoSamples = 40;

BoardObservation Observe(const std::string& name, const cv::Mat& image, const BoardSpec& board) {
  return {name, image.size(), FindBoard(image, board)};
}

std::vector<BoardObservation> ObservePhotos(const std::string& folder, const BoardSpec& board, std::ostream& out) {
  if (!fs::is_directory(folder)) throw IoError(folder + ": folder of calibration photos not found");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && detail::IsPhoto(entry.path().string()))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw IoError(folder + ": no photos (.jpg, .jpeg, .png, .bmp, .tif) in it");
  std::vector<BoardObservation> observations;
  for (size_t i = 0; i < files.size(); ++i) {
    const cv::Mat image = cv::imread(files[i].string(), cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw IoError(files[i].string() + ": cannot be read as an image");
    observations.push_back(Observe(files[i].filename().string(), image, board));
    out << fmt::format("\r  photo {}/{}", i + 1, files.size()) << std::flush;
  }
  out << "\n";
  return observations;
}

std::vector<BoardObservation> ObserveVideo(const std::string& path, int every, const BoardSpec& board,
                                           std::ostream& out) {
  cv::VideoCapture video(path);
  if (!video.isOpened()) throw IoError(path + ": cannot be opened as a video");
  const int count = static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT));
  const int step = every > 0 ? every : std::max(1, count / kVideoSamples);
  std::vector<BoardObservation> observations;
  cv::Mat frame;
  for (int f = 0; video.read(frame); ++f) {
    if (f % step != 0) continue;
    observations.push_back(Observe(fmt::format("frame {}", f), frame, board));
    out << fmt::format("\r  frame {}/{}", f + 1, count) << std::flush;
  }
  out << "\n";
  if (observations.empty()) throw IoError(path + ": no frame could be decoded");
  return observations;
}

void PrintIntrinsics(const IntrinsicResult& r, std::ostream& out) {
  out << fmt::format("K: fx {:.2f} fy {:.2f} cx {:.2f} cy {:.2f} px ({} x {})\n", r.K(0, 0), r.K(1, 1), r.K(0, 2),
                     r.K(1, 2), r.size.width, r.size.height);
  out << fmt::format("distortion (k1 k2 p1 p2 k3): {:.5f} {:.5f} {:.5f} {:.5f} {:.5f}\n", r.distortion[0],
                     r.distortion[1], r.distortion[2], r.distortion[3], r.distortion[4]);
  int used = 0;
  for (const ViewReport& v : r.views) {
    used += v.used;
    if (v.used) out << fmt::format("  {:<28} used, {:.2f} px\n", v.name, v.rms_px);
    else out << fmt::format("  {:<28} left out: {}\n", v.name, v.rejected);
  }
  out << fmt::format("reprojection RMS {:.3f} px over {} of {} views\n", r.rms_px, used, r.views.size());
}

}  // namespace

bool detail::IsPhoto(const std::string& path) {
  static const std::set<std::string> kExtensions = {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff"};
  return kExtensions.count(detail::Lowercase(fs::path(path).extension().string())) > 0;
}

int RunCalibrateIntrinsics(const CalibrateIntrinsicsArgs& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.images.empty() == args.video.empty()) throw std::invalid_argument("give either --images or --video");
    const BoardSpec board = ParseBoardSpec(args.board);
    out << fmt::format("tcap calibrate intrinsics: {} in {}\n", board.ToString(),
                       args.images.empty() ? args.video : args.images);
    const std::vector<BoardObservation> observations =
        args.images.empty() ? ObserveVideo(args.video, args.every, board, out) : ObservePhotos(args.images, board, out);
    for (const BoardObservation& o : observations) {
      if (o.board)
        out << fmt::format("  {:<28} board found, squares {:.0f} px, edges {:.1f} px wide ({:.0f} % of a square)\n",
                           o.name, o.board->square_px, o.board->sharpness_px, 100 * o.board->RelativeBlur());
      else out << fmt::format("  {:<28} no board\n", o.name);
    }
    const IntrinsicResult result = CalibrateIntrinsics(observations, board);
    PrintIntrinsics(result, out);
    if (!args.out.empty()) {
      const Camera camera(args.camera, result.K, Eigen::Matrix<double, 3, 4>::Identity(), result.size.width,
                          result.size.height, result.distortion);
      SaveCalibration(args.out, {camera});
      out << "wrote " << args.out << " (camera \"" << args.camera << "\", identity pose)\n";
    }
    if (!args.coverage.empty()) {
      detail::CreateParentFolder(args.coverage);
      if (!cv::imwrite(args.coverage, CoveragePicture(result, board)))
        throw IoError(args.coverage + ": cannot write the coverage picture");
      out << "wrote " << args.coverage << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    err << "tcap calibrate intrinsics: camera \"" << args.camera << "\": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace tcap
