#include "edge/detectors/palm_decoder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

constexpr int kValues = 19;

}  // namespace

void PalmDecoderOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("PalmDecoderOptions.") + field + " is out of range");
  };
  require(min_score >= 0 && min_score < 1, "min_score (in [0, 1))");
  require(nms_iou > 0 && nms_iou <= 1, "nms_iou (in (0, 1])");
  require(score_clip > 0, "score_clip (> 0)");
  require(max_palms >= 1, "max_palms (>= 1)");
}

std::vector<PalmAnchor> PalmAnchors(int input_size, const std::vector<int>& strides) {
  if (input_size <= 0) throw std::invalid_argument("PalmAnchors: input_size must be > 0");
  std::vector<PalmAnchor> anchors;
  for (size_t layer = 0; layer < strides.size();) {
    if (strides[layer] <= 0) throw std::invalid_argument("PalmAnchors: strides must be > 0");
    // Consecutive layers with the same stride share a grid: 2 anchors per layer and cell
    // (aspect ratio 1 and the interpolated scale), identical with a fixed anchor size.
    size_t last = layer;
    while (last < strides.size() && strides[last] == strides[layer]) ++last;
    const int per_cell = 2 * static_cast<int>(last - layer);
    const int grid = static_cast<int>(std::ceil(static_cast<double>(input_size) / strides[layer]));
    for (int y = 0; y < grid; ++y) {
      for (int x = 0; x < grid; ++x) {
        for (int a = 0; a < per_cell; ++a) anchors.emplace_back((x + 0.5) / grid, (y + 0.5) / grid);
      }
    }
    layer = last;
  }
  return anchors;
}

std::vector<Palm> WeightedNms(std::vector<Palm> palms, double iou) {
  std::stable_sort(palms.begin(), palms.end(), [](const Palm& a, const Palm& b) { return a.score > b.score; });
  std::vector<Palm> out;
  std::vector<bool> used(palms.size(), false);
  for (size_t i = 0; i < palms.size(); ++i) {
    if (used[i]) continue;
    Palm mean;
    double weight = 0;
    for (size_t j = i; j < palms.size(); ++j) {
      if (used[j] || (j != i && IntersectionOverUnion(palms[i].Box(), palms[j].Box()) <= iou)) continue;
      used[j] = true;
      mean.centre += palms[j].score * palms[j].centre;
      mean.size += palms[j].score * palms[j].size;
      mean.keypoints += palms[j].score * palms[j].keypoints;
      weight += palms[j].score;
    }
    if (weight > 0) {
      mean.centre /= weight;
      mean.size /= weight;
      mean.keypoints /= weight;
    } else {
      mean = palms[i];
    }
    mean.score = palms[i].score;
    out.push_back(mean);
  }
  return out;
}

std::vector<Palm> DecodePalms(const std::vector<float>& raw, const std::vector<PalmAnchor>& anchors, int input_size,
                              const PalmDecoderOptions& options) {
  options.Validate();
  if (raw.size() != anchors.size() * kValues) {
    throw std::invalid_argument("DecodePalms: the palm detector output has " + std::to_string(raw.size()) +
                                " values, expected " + std::to_string(anchors.size()) + " anchors x 19");
  }
  const double s = input_size;
  std::vector<Palm> palms;
  for (size_t i = 0; i < anchors.size(); ++i) {
    const float* v = raw.data() + i * kValues;
    const double logit = std::clamp(static_cast<double>(v[0]), -options.score_clip, options.score_clip);
    const double score = 1.0 / (1.0 + std::exp(-logit));
    if (score < options.min_score) continue;
    Palm p;
    p.score = score;
    const Eigen::Vector2d anchor = anchors[i] * s;  // the anchor centre in input pixels
    p.centre = anchor + Eigen::Vector2d(v[1], v[2]);
    p.size = Eigen::Vector2d(v[3], v[4]);
    for (int k = 0; k < 7; ++k) p.keypoints.col(k) = anchor + Eigen::Vector2d(v[5 + 2 * k], v[6 + 2 * k]);
    palms.push_back(p);
  }
  std::vector<Palm> kept = WeightedNms(std::move(palms), options.nms_iou);
  if (static_cast<int>(kept.size()) > options.max_palms) kept.resize(options.max_palms);
  return kept;
}

}  // namespace tcap
