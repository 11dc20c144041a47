#include "fusion/feedback/occupancy_map.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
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
    meshes.push_back({static_cast<int>(i), people[i].vertices, people[i].faces});
    ids.push_back(people[i].person_id);
  }
  RenderOptions render;
  render.scale = options.scale;
  const LabelImage image = RenderLabels(camera, meshes, render);
  std::vector<uint8_t> labels(image.labels.size());
  for (size_t p = 0; p < labels.size(); ++p) labels[p] = static_cast<uint8_t>(image.labels[p] + 1);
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
  distance_.assign(person_ids_.size(), {});
  const cv::Mat labels(height_, width_, CV_8U, labels_.data());
  cv::Mat outside, distance;
  for (size_t i = 0; i < person_ids_.size(); ++i) {
    // Non-zero away from person i's mask: the transform gives each pixel its distance to it.
    cv::compare(labels, static_cast<double>(i + 1), outside, cv::CMP_NE);
    if (cv::countNonZero(outside) == width_ * height_) {
      distance_[i].assign(labels_.size(), 1e9f);  // not visible in this view
      continue;
    }
    cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_5);
    distance_[i].assign(distance.ptr<float>(0), distance.ptr<float>(0) + labels_.size());
  }
}

double OccupancyMap::Tau(int index, const Eigen::Vector2d& pixel) const {
  if (index < 0 || index >= static_cast<int>(person_ids_.size())) return 0.0;
  const int x = static_cast<int>(std::floor(pixel.x() * width_ / full_width_));
  const int y = static_cast<int>(std::floor(pixel.y() * height_ / full_height_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
  const double mask_px_per_image_px = static_cast<double>(width_) / full_width_;
  const double d = distance_[index][static_cast<size_t>(y) * width_ + x] / mask_px_per_image_px;
  return std::max(0.0, 1.0 - d / falloff_px_);
}

std::vector<float> OccupancyMap::TauImage(int index) const {
  std::vector<float> out(labels_.size(), 0.0f);
  if (index < 0 || index >= static_cast<int>(person_ids_.size())) return out;
  const double mask_px_per_image_px = static_cast<double>(width_) / full_width_;
  for (size_t p = 0; p < out.size(); ++p) {
    out[p] = static_cast<float>(std::max(0.0, 1.0 - distance_[index][p] / mask_px_per_image_px / falloff_px_));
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
