#include "edge/detectors/dlib_face_detector.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "edge/detectors/last_frame_memory.h"
#include "edge/detectors/search_schedule.h"

namespace tcap {
namespace {

constexpr int kFaceLandmarks = 68;

void Require(bool ok, const char* field) {
  if (!ok) throw std::invalid_argument(std::string("DlibFaceOptions: invalid ") + field);
}

std::shared_ptr<const dlib::shape_predictor> LoadPredictor(const std::string& path) {
  const std::string fix = "; install it with `apt-get install libdlib-data` (scripts/setup.sh) or set predictor_path";
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("DlibFaceLandmarkDetector: the face landmark model " + path + " does not exist" + fix);
  }
  auto predictor = std::make_shared<dlib::shape_predictor>();
  try {
    dlib::deserialize(path) >> *predictor;
  } catch (const std::exception& e) {
    throw std::runtime_error("DlibFaceLandmarkDetector: " + path + " is not a dlib shape predictor (corrupt or truncated: " +
                             e.what() + ")" + fix);
  }
  if (predictor->num_parts() != kFaceLandmarks) {
    throw std::runtime_error("DlibFaceLandmarkDetector: " + path + " predicts " + std::to_string(predictor->num_parts()) +
                             " landmarks, not the 68 of iBUG 300-W; use shape_predictor_68_face_landmarks.dat");
  }
  return predictor;
}

/// One predictor per path for the whole process: loading takes about 0.7 s and 100 MB.
std::shared_ptr<const dlib::shape_predictor> SharedPredictor(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const dlib::shape_predictor>> loaded;
  const std::lock_guard lock(mutex);  // held while loading: a second caller waits rather than loading twice
  if (auto predictor = loaded[path].lock()) return predictor;
  auto predictor = LoadPredictor(path);
  loaded[path] = predictor;
  return predictor;
}

}  // namespace

void DlibFaceOptions::Validate() const {
  Require(!predictor_path.empty(), "predictor_path (empty)");
  Require(roi_margin >= 0 && roi_margin <= 2, "roi_margin (must be in [0, 2])");
  Require(hog_roi_px >= 40 && hog_roi_px <= 2000, "hog_roi_px (must be in [40, 2000])");
  Require(std::isfinite(hog_threshold), "hog_threshold (not finite)");
  Require(fallback_box_scale > 0 && fallback_box_scale <= 1, "fallback_box_scale (must be in (0, 1])");
  Require(hog_confidence > 0 && hog_confidence <= 1, "hog_confidence (must be in (0, 1])");
  Require(fallback_confidence > 0 && fallback_confidence <= 1, "fallback_confidence (must be in (0, 1])");
  Require(hog_search_interval >= 1, "hog_search_interval (must be >= 1)");
}

struct DlibFaceLandmarkDetector::Impl {
  /// A face to track: its landmarks' extent (image pixels) and HOG's box relative to it.
  struct TrackedFace {
    Eigen::Vector2d centre;       // of the landmarks' extent
    double extent = 0;            // its larger side
    Eigen::Vector2d box_offset;   // (HOG box centre - centre) / extent
    double box_scale = 0;         // HOG box side / extent
  };
  std::shared_ptr<const dlib::shape_predictor> predictor;
  dlib::frontal_face_detector hog = dlib::get_frontal_face_detector();
  LastFrameMemory<TrackedFace> tracked;
  SearchSchedule schedule;
  explicit Impl(const DlibFaceOptions& o)
      : schedule(o.track ? o.hog_search_interval : 1, 0.3, "DlibFaceOptions.hog_search_interval") {}
};

DlibFaceLandmarkDetector::DlibFaceLandmarkDetector(DlibFaceOptions options) : options_(std::move(options)) {
  options_.Validate();
  impl_ = std::make_unique<Impl>(options_);
  impl_->predictor = SharedPredictor(options_.predictor_path);
}

DlibFaceLandmarkDetector::~DlibFaceLandmarkDetector() = default;

std::optional<FaceDetection> DlibFaceLandmarkDetector::Detect(const ViewFrame& frame, const PixelBox& roi) {
  const cv::Mat* image = frame.image;
  if (!image || image->empty() || image->depth() != CV_8U || (image->channels() != 1 && image->channels() != 3)) {
    throw std::invalid_argument("DlibFaceLandmarkDetector: view " + std::to_string(frame.view) + " frame " +
                                std::to_string(frame.frame) + " has no 8-bit BGR or grayscale image");
  }
  if (!(roi.width > 0 && roi.height > 0)) return std::nullopt;

  // The RoI with its margin, clipped to the image, resized so that the RoI's longer side is hog_roi_px.
  const double mx = options_.roi_margin * roi.width, my = options_.roi_margin * roi.height;
  const cv::Rect wanted(cv::Point(static_cast<int>(std::floor(roi.x - mx)), static_cast<int>(std::floor(roi.y - my))),
                        cv::Point(static_cast<int>(std::ceil(roi.x + roi.width + mx)),
                                  static_cast<int>(std::ceil(roi.y + roi.height + my))));
  const cv::Rect crop = wanted & cv::Rect(0, 0, image->cols, image->rows);
  if (crop.area() == 0) return std::nullopt;
  const double scale = options_.hog_roi_px / std::max(roi.width, roi.height);
  cv::Mat gray, scaled;
  if (image->channels() == 3) {
    cv::cvtColor((*image)(crop), gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = (*image)(crop);
  }
  cv::resize(gray, scaled, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const dlib::cv_image<unsigned char> pixels(scaled);

  // The RoI in the scaled crop; of HOG's faces, the one centred in the RoI nearest its centre.
  const double rx = (roi.x - crop.x) * scale, ry = (roi.y - crop.y) * scale;
  const double rw = roi.width * scale, rh = roi.height * scale;
  const dlib::dpoint roi_centre(rx + rw / 2, ry + rh / 2);
  // Image pixel <-> scaled crop: pixel centres map as cv::resize maps them.
  const auto to_scaled = [&](const Eigen::Vector2d& xy) {
    return Eigen::Vector2d((xy.x() + 0.5 - crop.x) * scale - 0.5, (xy.y() + 0.5 - crop.y) * scale - 0.5);
  };
  const auto to_image = [&](double sx, double sy) {
    return Eigen::Vector2d(crop.x + (sx + 0.5) / scale - 0.5, crop.y + (sy + 0.5) / scale - 0.5);
  };
  std::optional<dlib::rectangle> face;
  const Impl::TrackedFace* track = nullptr;
  if (options_.track) {
    double best = std::numeric_limits<double>::infinity();
    for (const Impl::TrackedFace& t : impl_->tracked.Previous(frame)) {
      const double d = (t.centre - roi.Centre()).norm();
      if (roi.Contains(t.centre) && d < best) best = d, track = &t;
    }
  }
  if (track) {
    const Eigen::Vector2d c = to_scaled(track->centre + track->extent * track->box_offset);
    const double side = track->box_scale * track->extent * scale;
    face = dlib::rectangle(std::lround(c.x() - side / 2), std::lround(c.y() - side / 2), std::lround(c.x() + side / 2),
                           std::lround(c.y() + side / 2));
    ++tracked_faces_;
  } else if (impl_->schedule.Due(frame, roi)) {
    // Of HOG's faces, the one centred in the RoI nearest its centre.
    impl_->schedule.Searched(frame, roi);
    std::vector<dlib::rect_detection> found;
    impl_->hog(pixels, found, options_.hog_threshold);
    ++hog_runs_;
    double best = std::numeric_limits<double>::infinity();
    for (const dlib::rect_detection& d : found) {
      const dlib::dpoint c = dlib::dcenter(d.rect);
      if (c.x() < rx || c.x() > rx + rw || c.y() < ry || c.y() > ry + rh) continue;
      const double distance = dlib::length(c - roi_centre);
      if (distance < best) best = distance, face = d.rect;
    }
  }
  const bool from_hog = face.has_value();  // found by HOG now, or tracked from a face HOG found
  if (!from_hog) {
    if (!options_.fallback_to_roi) return std::nullopt;
    const auto side = static_cast<unsigned long>(std::lround(options_.fallback_box_scale * std::min(rw, rh)));
    face = dlib::centered_rect(dlib::point(roi_centre), side, side);
  }

  const dlib::full_object_detection shape = (*impl_->predictor)(pixels, *face);
  const double confidence = from_hog ? options_.hog_confidence : options_.fallback_confidence;
  FaceDetection out;
  out.landmarks.resize(3, kFaceLandmarks);
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (int k = 0; k < kFaceLandmarks; ++k) {
    const dlib::point p = shape.part(k);
    const Eigen::Vector2d xy = to_image(p.x(), p.y());
    const bool inside = xy.x() >= 0 && xy.y() >= 0 && xy.x() <= image->cols - 1 && xy.y() <= image->rows - 1;
    out.landmarks.col(k) << xy, inside ? confidence : 0.0;
    if (inside) low = low.cwiseMin(xy), high = high.cwiseMax(xy);
  }
  if (!(low.array() <= high.array()).all()) return std::nullopt;  // every landmark fell off the image
  out.box = PixelBox{low.x(), low.y(), high.x() - low.x(), high.y() - low.y()};
  if (options_.track && from_hog) {
    Impl::TrackedFace t;
    t.centre = 0.5 * (low + high);
    t.extent = std::max(1.0, (high - low).maxCoeff());
    if (track) {
      t.box_offset = track->box_offset, t.box_scale = track->box_scale;
    } else {  // HOG's box (scaled crop) in image pixels, relative to this extent
      const dlib::dpoint c = dlib::dcenter(*face);
      t.box_offset = (to_image(c.x(), c.y()) - t.centre) / t.extent;
      t.box_scale = face->width() / scale / t.extent;
    }
    impl_->tracked.Record(frame, t);
  }
  return out;
}

}  // namespace tcap
