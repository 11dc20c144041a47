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

/// A frame that Detect can read: 8-bit BGR or grayscale.
void CheckImage(const ViewFrame& frame) {
  const cv::Mat* image = frame.image;
  if (!image || image->empty() || image->depth() != CV_8U || (image->channels() != 1 && image->channels() != 3)) {
    throw std::invalid_argument("DlibFaceLandmarkDetector: view " + std::to_string(frame.view) + " frame " +
                                std::to_string(frame.frame) + " has no 8-bit BGR or grayscale image");
  }
}

/// What HOG and the predictor look at: the RoI with its margin, clipped to the image, in gray,
/// resized so that the RoI's longer side is hog_roi_px; and the RoI in it.
struct RoiCrop {
  cv::Rect crop;   // image pixels
  double scale = 0;
  cv::Mat scaled;  // the crop, gray and resized
  double rx = 0, ry = 0, rw = 0, rh = 0;  // the RoI in `scaled`
  dlib::dpoint roi_centre;

  /// Image pixel -> scaled crop: pixel centres map as cv::resize maps them.
  Eigen::Vector2d ToScaled(const Eigen::Vector2d& xy) const {
    return Eigen::Vector2d((xy.x() + 0.5 - crop.x) * scale - 0.5, (xy.y() + 0.5 - crop.y) * scale - 0.5);
  }
  /// Scaled crop -> image pixel, the inverse of ToScaled.
  Eigen::Vector2d ToImage(double sx, double sy) const {
    return Eigen::Vector2d(crop.x + (sx + 0.5) / scale - 0.5, crop.y + (sy + 0.5) / scale - 0.5);
  }
};

/// The crop of `roi` in `image`; nothing when it lies off the image.
std::optional<RoiCrop> CropRoi(const cv::Mat& image, const PixelBox& roi, const DlibFaceOptions& options) {
  RoiCrop c;
  const double mx = options.roi_margin * roi.width, my = options.roi_margin * roi.height;
  const cv::Rect wanted(cv::Point(static_cast<int>(std::floor(roi.x - mx)), static_cast<int>(std::floor(roi.y - my))),
                        cv::Point(static_cast<int>(std::ceil(roi.x + roi.width + mx)),
                                  static_cast<int>(std::ceil(roi.y + roi.height + my))));
  c.crop = wanted & cv::Rect(0, 0, image.cols, image.rows);
  if (c.crop.area() == 0) return std::nullopt;
  c.scale = options.hog_roi_px / std::max(roi.width, roi.height);
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image(c.crop), gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image(c.crop);
  }
  cv::resize(gray, c.scaled, cv::Size(), c.scale, c.scale, c.scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  c.rx = (roi.x - c.crop.x) * c.scale, c.ry = (roi.y - c.crop.y) * c.scale;
  c.rw = roi.width * c.scale, c.rh = roi.height * c.scale;
  c.roi_centre = dlib::dpoint(c.rx + c.rw / 2, c.ry + c.rh / 2);
  return c;
}

/// Of HOG's faces, the one centred in the RoI nearest its centre; nothing when none is.
std::optional<dlib::rectangle> NearestCentred(const std::vector<dlib::rect_detection>& found, const RoiCrop& c) {
  std::optional<dlib::rectangle> face;
  double best = std::numeric_limits<double>::infinity();
  for (const dlib::rect_detection& d : found) {
    const dlib::dpoint centre = dlib::dcenter(d.rect);
    if (centre.x() < c.rx || centre.x() > c.rx + c.rw || centre.y() < c.ry || centre.y() > c.ry + c.rh) continue;
    const double distance = dlib::length(centre - c.roi_centre);
    if (distance < best) best = distance, face = d.rect;
  }
  return face;
}

/// The predicted landmarks in image pixels (confidence 0 off the image) and the extent,
/// low to high, of those on it.
struct ImageLandmarks {
  Eigen::Matrix3Xd landmarks;
  Eigen::Vector2d low, high;

  ImageLandmarks(const dlib::full_object_detection& shape, const RoiCrop& c, const cv::Mat& image, double confidence)
      : landmarks(3, kFaceLandmarks) {
    low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (int k = 0; k < kFaceLandmarks; ++k) {
      const dlib::point p = shape.part(k);
      const Eigen::Vector2d xy = c.ToImage(p.x(), p.y());
      const bool inside = xy.x() >= 0 && xy.y() >= 0 && xy.x() <= image.cols - 1 && xy.y() <= image.rows - 1;
      landmarks.col(k) << xy, inside ? confidence : 0.0;
      if (inside) low = low.cwiseMin(xy), high = high.cwiseMax(xy);
    }
  }
  /// Whether every landmark fell off the image.
  bool Empty() const { return !(low.array() <= high.array()).all(); }
};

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

  /// The face of the last frame whose centre lies in `roi`, nearest its centre; null when none does.
  const TrackedFace* NearestTrack(const ViewFrame& frame, const PixelBox& roi) const {
    const TrackedFace* track = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const TrackedFace& t : tracked.Previous(frame)) {
      const double d = (t.centre - roi.Centre()).norm();
      if (roi.Contains(t.centre) && d < best) best = d, track = &t;
    }
    return track;
  }

  /// Where HOG would find `track`'s face (scaled crop), from its landmarks' extent.
  static dlib::rectangle TrackedBox(const TrackedFace& track, const RoiCrop& crop) {
    const Eigen::Vector2d c = crop.ToScaled(track.centre + track.extent * track.box_offset);
    const double side = track.box_scale * track.extent * crop.scale;
    return dlib::rectangle(std::lround(c.x() - side / 2), std::lround(c.y() - side / 2), std::lround(c.x() + side / 2),
                           std::lround(c.y() + side / 2));
  }

  /// The face to track from `marks`: HOG's box relative to them, kept from `track` where the
  /// face was tracked, else from `face` (HOG's, scaled crop).
  static TrackedFace ToTrack(const ImageLandmarks& marks, const TrackedFace* track, const dlib::rectangle& face,
                             const RoiCrop& crop) {
    TrackedFace t;
    t.centre = 0.5 * (marks.low + marks.high);
    t.extent = std::max(1.0, (marks.high - marks.low).maxCoeff());
    if (track) {
      t.box_offset = track->box_offset, t.box_scale = track->box_scale;
    } else {  // HOG's box (scaled crop) in image pixels, relative to this extent
      const dlib::dpoint c = dlib::dcenter(face);
      t.box_offset = (crop.ToImage(c.x(), c.y()) - t.centre) / t.extent;
      t.box_scale = face.width() / crop.scale / t.extent;
    }
    return t;
  }
};

DlibFaceLandmarkDetector::DlibFaceLandmarkDetector(DlibFaceOptions options) : options_(std::move(options)) {
  options_.Validate();
  impl_ = std::make_unique<Impl>(options_);
  impl_->predictor = SharedPredictor(options_.predictor_path);
}

DlibFaceLandmarkDetector::~DlibFaceLandmarkDetector() = default;

std::optional<FaceDetection> DlibFaceLandmarkDetector::Detect(const ViewFrame& frame, const PixelBox& roi) {
  CheckImage(frame);
  if (!(roi.width > 0 && roi.height > 0)) return std::nullopt;
  const std::optional<RoiCrop> crop = CropRoi(*frame.image, roi, options_);
  if (!crop) return std::nullopt;
  const dlib::cv_image<unsigned char> pixels(crop->scaled);

  // The face box: the tracked face's, else HOG's (when its search is due), else the RoI's centre.
  std::optional<dlib::rectangle> face;
  const Impl::TrackedFace* track = options_.track ? impl_->NearestTrack(frame, roi) : nullptr;
  if (track) {
    face = Impl::TrackedBox(*track, *crop);
    ++tracked_faces_;
  } else if (impl_->schedule.Due(frame, roi)) {
    impl_->schedule.Searched(frame, roi);
    std::vector<dlib::rect_detection> found;
    impl_->hog(pixels, found, options_.hog_threshold);
    ++hog_runs_;
    face = NearestCentred(found, *crop);
  }
  const bool from_hog = face.has_value();  // found by HOG now, or tracked from a face HOG found
  if (!from_hog) {
    if (!options_.fallback_to_roi) return std::nullopt;
    const double fallback_side = options_.fallback_box_scale * std::min(crop->rw, crop->rh);
    const auto side = static_cast<unsigned long>(std::lround(fallback_side));
    face = dlib::centered_rect(dlib::point(crop->roi_centre), side, side);
  }

  const ImageLandmarks marks((*impl_->predictor)(pixels, *face), *crop, *frame.image,
                             from_hog ? options_.hog_confidence : options_.fallback_confidence);
  if (marks.Empty()) return std::nullopt;  // every landmark fell off the image
  FaceDetection out;
  out.landmarks = marks.landmarks;
  out.box = PixelBox{marks.low.x(), marks.low.y(), marks.high.x() - marks.low.x(), marks.high.y() - marks.low.y()};
  if (options_.track && from_hog) impl_->tracked.Record(frame, Impl::ToTrack(marks, track, *face, *crop));
  return out;
}

}  // namespace tcap
