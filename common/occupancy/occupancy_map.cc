#include "common/occupancy/occupancy_map.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tcap {

void OccupancyOptions::Validate() const {
  if (!(scale > 0 && scale <= 1)) throw std::invalid_argument("OccupancyOptions.scale must be in (0, 1]");
  if (!(falloff_px > 0)) throw std::invalid_argument("OccupancyOptions.falloff_px must be > 0");
}

OccupancyMap OccupancyMap::Render(const Camera& camera, const std::vector<OccupantMesh>& people,
                                  const OccupancyOptions& options) {
  options.Validate();
  if (people.size() > 254) throw std::invalid_argument("OccupancyMap: at most 254 people per view");
  std::vector<RenderMesh> meshes;
  std::vector<int> ids;
  for (size_t i = 0; i < people.size(); ++i) {
    meshes.push_back({static_cast<int>(i), people[i].vertices, people[i].faces, people[i].closed});
    ids.push_back(people[i].person_id);
  }
  RenderOptions render;
  render.scale = options.scale;
  // One image per thread, reused: a fresh one per view costs page faults.
  thread_local LabelImage image;
  RenderLabels(camera, meshes, render, &image);
  // Renderer labels are mesh indices < 254 or -1, so +1 fits a byte (0 = background).
  std::vector<uint8_t> labels(image.labels.size());
  std::transform(image.labels.begin(), image.labels.end(), labels.begin(),
                 [](int16_t label) { return static_cast<uint8_t>(label + 1); });
  return FromLabels(image.width, image.height, camera.width(), camera.height(), std::move(ids), std::move(labels),
                    options.falloff_px);
}

OccupancyMap OccupancyMap::FromLabels(int width, int height, int full_width, int full_height,
                                      std::vector<int> person_ids, std::vector<uint8_t> labels, double falloff_px) {
  if (width <= 0 || height <= 0 || full_width <= 0 || full_height <= 0 ||
      labels.size() != static_cast<size_t>(width) * height || !(falloff_px > 0)) {
    throw std::invalid_argument("OccupancyMap: a " + std::to_string(width) + " x " + std::to_string(height) +
                                " mask needs as many labels, positive image sizes and fall-off");
  }
  for (uint8_t l : labels) {
    if (l > person_ids.size()) throw std::invalid_argument("OccupancyMap: label " + std::to_string(l) + " names no person");
  }
  OccupancyMap map;
  map.width_ = width;
  map.height_ = height;
  map.full_width_ = full_width;
  map.full_height_ = full_height;
  map.falloff_px_ = falloff_px;
  map.person_ids_ = std::move(person_ids);
  map.labels_ = std::move(labels);
  map.ComputeDistances();
  return map;
}

void OccupancyMap::ComputeDistances() {
  const int people = static_cast<int>(person_ids_.size());
  // Each person's mask bounds in one pass over the labels.
  std::vector<int> min_x(people, width_), max_x(people, -1), min_y(people, height_), max_y(people, -1);
  for (int y = 0; y < height_; ++y) {
    const uint8_t* row = labels_.data() + static_cast<size_t>(y) * width_;
    for (int x = 0; x < width_; ++x) {
      if (row[x] == 0) continue;
      const int i = row[x] - 1;
      min_x[i] = std::min(min_x[i], x);
      max_x[i] = std::max(max_x[i], x);
      min_y[i] = std::min(min_y[i], y);
      max_y[i] = std::max(max_y[i], y);
    }
  }
  // Beyond the fall-off tau is 0, so the field needs the mask's box grown by it (+1 for
  // the mask pixel's own extent).
  const int margin = static_cast<int>(std::ceil(falloff_px_ * width_ / full_width_)) + 1;
  distance_.assign(people, {});
  const cv::Mat labels(height_, width_, CV_8U, labels_.data());
  cv::Mat outside, distance;
  for (int i = 0; i < people; ++i) {
    if (max_x[i] < 0) continue;  // not visible in this view
    DistanceField& field = distance_[i];
    field.x0 = std::max(0, min_x[i] - margin);
    field.y0 = std::max(0, min_y[i] - margin);
    field.width = std::min(width_ - 1, max_x[i] + margin) - field.x0 + 1;
    field.height = std::min(height_ - 1, max_y[i] + margin) - field.y0 + 1;
    // Non-zero away from person i's mask: the transform gives each pixel its distance to it.
    cv::compare(labels(cv::Rect(field.x0, field.y0, field.width, field.height)), static_cast<double>(i + 1), outside,
                cv::CMP_NE);
    cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_5);
    field.values.resize(static_cast<size_t>(field.width) * field.height);
    for (int y = 0; y < field.height; ++y) {
      std::copy_n(distance.ptr<float>(y), field.width, field.values.data() + static_cast<size_t>(y) * field.width);
    }
  }
}

float OccupancyMap::Distance(int index, int x, int y) const {
  const DistanceField& field = distance_[index];
  const int fx = x - field.x0, fy = y - field.y0;
  if (fx < 0 || fy < 0 || fx >= field.width || fy >= field.height) return std::numeric_limits<float>::infinity();
  return field.values[static_cast<size_t>(fy) * field.width + fx];
}

double OccupancyMap::Tau(int index, const Eigen::Vector2d& pixel) const {
  if (index < 0 || index >= static_cast<int>(person_ids_.size())) return 0.0;
  const int x = static_cast<int>(std::floor(pixel.x() * width_ / full_width_));
  const int y = static_cast<int>(std::floor(pixel.y() * height_ / full_height_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
  const double mask_px_per_image_px = static_cast<double>(width_) / full_width_;
  const double d = Distance(index, x, y) / mask_px_per_image_px;
  return std::max(0.0, 1.0 - d / falloff_px_);
}

std::vector<float> OccupancyMap::TauImage(int index) const {
  std::vector<float> out(labels_.size(), 0.0f);
  if (index < 0 || index >= static_cast<int>(person_ids_.size())) return out;
  const double mask_px_per_image_px = static_cast<double>(width_) / full_width_;
  const DistanceField& field = distance_[index];
  for (int y = field.y0; y < field.y0 + field.height; ++y) {
    for (int x = field.x0; x < field.x0 + field.width; ++x) {
      out[static_cast<size_t>(y) * width_ + x] =
          static_cast<float>(std::max(0.0, 1.0 - Distance(index, x, y) / mask_px_per_image_px / falloff_px_));
    }
  }
  return out;
}

void AttachOccupancy(const OccupancyMap& map, ViewDetections* detections) {
  detections->tau_person_ids = map.person_ids();
  const int n = static_cast<int>(map.person_ids().size());
  for (auto& joint : detections->candidates) {
    for (JointCandidate& c : joint) {
      c.tau.resize(n);
      for (int i = 0; i < n; ++i) c.tau[i] = static_cast<float>(map.Tau(i, c.pixel));
    }
  }
}

}  // namespace tcap
