#include "calibration/intrinsics/intrinsic_calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tcap {
namespace {

/// The observations fit to calibrate: board found, sharp enough, same size as the first.
std::vector<int> Usable(const std::vector<BoardObservation>& observations, const IntrinsicOptions& options,
                        std::vector<ViewReport>* reports, cv::Size* size) {
  std::vector<int> usable;
  for (size_t i = 0; i < observations.size(); ++i) {
    const BoardObservation& o = observations[i];
    ViewReport& report = (*reports)[i];
    report.name = o.name;
    if (!o.board) {
      report.rejected = "board not found (not in view, partly hidden, or not the given size)";
    } else if (o.board->RelativeBlur() > options.max_relative_blur) {
      report.rejected = fmt::format("too blurred (edges {:.0f} % of a square wide, limit {:.0f} %)",
                                    100 * o.board->RelativeBlur(), 100 * options.max_relative_blur);
    } else if (!usable.empty() && o.size != *size) {
      report.rejected = fmt::format("{} x {} differs from the first view's {} x {}", o.size.width, o.size.height,
                                    size->width, size->height);
    } else {
      if (usable.empty()) *size = o.size;
      usable.push_back(static_cast<int>(i));
    }
  }
  return usable;
}

/// calibrateCamera over the given views; per-view RMS in `per_view`.
double Calibrate(const std::vector<BoardObservation>& observations, const std::vector<int>& views,
                 const BoardSpec& board, cv::Size size, const IntrinsicOptions& options, cv::Mat* K, cv::Mat* dist,
                 std::vector<double>* per_view) {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (int i : views) {
    object.push_back(observations[i].board->ObjectPoints(board));
    image.push_back(observations[i].board->corners);
  }
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intrinsics, std_extrinsics, errors;
  const int flags = options.fit_k3 ? 0 : cv::CALIB_FIX_K3;
  const double rms = cv::calibrateCamera(object, image, size, *K, *dist, rvecs, tvecs, std_intrinsics,
                                         std_extrinsics, errors, flags);
  per_view->assign(errors.begin<double>(), errors.end<double>());
  return rms;
}

std::string TooFewViews(size_t found, int needed) {
  return fmt::format(
      "{} usable board views, {} needed: take more photos (or a longer video) with the whole board in view, sharp, "
      "tilted at several angles and reaching the image corners",
      found, needed);
}

}  // namespace

void IntrinsicOptions::Validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("IntrinsicOptions: ") + what);
  };
  require(min_views >= 3, "min_views must be >= 3");
  require(max_relative_blur > 0, "max_relative_blur must be > 0");
  require(outlier_factor > 1, "outlier_factor must be > 1");
}

IntrinsicResult CalibrateIntrinsics(const std::vector<BoardObservation>& observations, const BoardSpec& board,
                                    const IntrinsicOptions& options) {
  options.Validate();
  IntrinsicResult result;
  result.views.resize(observations.size());
  std::vector<int> views = Usable(observations, options, &result.views, &result.size);
  const bool none_found = std::none_of(observations.begin(), observations.end(),
                                       [](const BoardObservation& o) { return o.board.has_value(); });
  if (none_found && !observations.empty())
    throw std::invalid_argument(fmt::format(
        "the board {} was found in none of the {} views: check --board, {}", board.ToString(), observations.size(),
        board.kind == BoardKind::kCharuco
            ? "which counts squares (not inner corners) and names the marker dictionary the board was printed with"
            : "which counts inner corners, not squares (a board of 5 x 8 squares has 4 x 7 inner corners)"));
  if (static_cast<int>(views.size()) < options.min_views)
    throw std::invalid_argument(TooFewViews(views.size(), options.min_views));
  cv::Mat K, dist;
  std::vector<double> per_view;
  Calibrate(observations, views, board, result.size, options, &K, &dist, &per_view);
  // Outliers by reprojection, judged against the median view, then once more without them.
  std::vector<double> sorted = per_view;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(1.0, options.outlier_factor * sorted[sorted.size() / 2]);
  std::vector<int> kept;
  for (size_t k = 0; k < views.size(); ++k) {
    if (per_view[k] <= limit) kept.push_back(views[k]);
    else result.views[views[k]].rejected = fmt::format("reprojection {:.2f} px, over {:.2f} px", per_view[k], limit);
  }
  if (kept.size() != views.size() && static_cast<int>(kept.size()) >= options.min_views) {
    views = kept;
    result.rms_px = Calibrate(observations, views, board, result.size, options, &K, &dist, &per_view);
  } else {
    for (int i : views) result.views[i].rejected.clear();  // too few would be left: keep them all
    result.rms_px = Calibrate(observations, views, board, result.size, options, &K, &dist, &per_view);
  }
  for (size_t k = 0; k < views.size(); ++k) {
    result.views[views[k]].used = true;
    result.views[views[k]].rms_px = per_view[k];
    result.used_views.push_back(*observations[views[k]].board);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) result.K(r, c) = K.at<double>(r, c);
  result.distortion.assign(dist.begin<double>(), dist.end<double>());
  result.distortion.resize(5, 0.0);
  return result;
}

cv::Mat CoveragePicture(const IntrinsicResult& result, const BoardSpec& board) {
  cv::Mat picture(result.size, CV_8UC3, cv::Scalar(30, 30, 30));
  const int radius = std::max(2, result.size.width / 200);
  for (size_t v = 0; v < result.used_views.size(); ++v) {
    const BoardView& view = result.used_views[v];
    // A colour per view, so overlapping boards stay apart.
    const double hue = 180.0 * static_cast<double>(v) / std::max<size_t>(1, result.used_views.size());
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 200, 255)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    const cv::Scalar colour(c[0], c[1], c[2]);
    // Neighbours along a row joined: the board's rows show, and a partial ChArUco view's gaps.
    for (const auto& [a, b] : view.RowNeighbours(board))
      cv::line(picture, view.corners[a], view.corners[b], colour, 1, cv::LINE_AA);
    for (const cv::Point2f& p : view.corners) cv::circle(picture, p, radius, colour, cv::FILLED, cv::LINE_AA);
  }
  return picture;
}

}  // namespace tcap
