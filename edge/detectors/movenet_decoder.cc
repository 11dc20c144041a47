#include "edge/detectors/movenet_decoder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

constexpr int kKeypoints = 17;

void CheckSize(const std::vector<float>& head, const MoveNetHeads& h, int channels, const char* name) {
  const size_t expected = static_cast<size_t>(h.rows) * h.cols * channels;
  if (head.size() != expected) {
    throw std::invalid_argument(std::string("DecodeMoveNet: head ") + name + " has " + std::to_string(head.size()) +
                                " values, expected " + std::to_string(h.rows) + " x " + std::to_string(h.cols) + " x " +
                                std::to_string(channels));
  }
}

// A person being decoded, in heatmap cells.
struct Centre {
  int y = 0, x = 0;
  double score = 0;
  Eigen::Matrix<double, 2, kKeypoints> regressed = Eigen::Matrix<double, 2, kKeypoints>::Zero();  // (y, x) per keypoint
  double y0 = 0, x0 = 0, y1 = 0, x1 = 0;  // box mask: y0 <= y < y1, x0 <= x < x1
};

/// Every head's size against the grid (the box heads only where given).
void CheckHeads(const MoveNetHeads& h) {
  if (h.rows <= 0 || h.cols <= 0) throw std::invalid_argument("DecodeMoveNet: empty heatmap grid");
  CheckSize(h.keypoint_heatmap, h, kKeypoints, "keypoint_heatmap");
  CheckSize(h.center_heatmap, h, 1, "center_heatmap");
  CheckSize(h.keypoint_regress, h, 2 * kKeypoints, "keypoint_regress");
  CheckSize(h.keypoint_offset, h, 2 * kKeypoints, "keypoint_offset");
  if (!h.box_scale.empty()) {
    CheckSize(h.box_scale, h, 2, "box_scale");
    CheckSize(h.box_offset, h, 2, "box_offset");
  }
}

/// The index of channel `c` of cell (y, x) in a head of `channels` channels (NHWC).
size_t At(const MoveNetHeads& h, int y, int x, int channels, int c) {
  return (static_cast<size_t>(y) * h.cols + x) * channels + c;
}

/// Step 1, centre peaks: local maxima of a max-pool with SAME padding (the window is clipped
/// at the border), the max_people highest.
std::vector<Centre> FindCentres(const MoveNetHeads& h, const MoveNetDecoderOptions& options) {
  const int rows = h.rows, cols = h.cols;
  std::vector<Centre> centres;
  const int half = options.peak_window / 2;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const float c = h.center_heatmap[At(h, y, x, 1, 0)];
      float pooled = c;
      for (int v = std::max(0, y - half); v <= std::min(rows - 1, y + half); ++v) {
        for (int u = std::max(0, x - half); u <= std::min(cols - 1, x + half); ++u)
          pooled = std::max(pooled, h.center_heatmap[At(h, v, u, 1, 0)]);
      }
      // A blank plateau (score 0) is no person.
      if (c > 0 && std::abs(c - pooled) < 1.0132789611816406e-06f) {
        Centre centre;
        centre.y = y, centre.x = x, centre.score = c;
        centres.push_back(centre);
      }
    }
  }
  // TopK: stable, so ties keep the row-major order TopKV2 gives them.
  std::stable_sort(centres.begin(), centres.end(), [](const Centre& a, const Centre& b) { return a.score > b.score; });
  if (static_cast<int>(centres.size()) > options.max_people) centres.resize(options.max_people);
  return centres;
}

/// Step 2: the regressed keypoints and the person box at centre `c` (the whole grid without
/// box heads).
void RegressAtCentre(const MoveNetHeads& h, bool boxes, Centre* centre) {
  Centre& c = *centre;
  const int rows = h.rows, cols = h.cols;
  for (int k = 0; k < kKeypoints; ++k) {
    c.regressed(0, k) = c.y + h.keypoint_regress[At(h, c.y, c.x, 34, 2 * k)];
    c.regressed(1, k) = c.x + h.keypoint_regress[At(h, c.y, c.x, 34, 2 * k + 1)];
  }
  if (boxes) {
    const double cy = c.y + h.box_offset[At(h, c.y, c.x, 2, 0)], cx = c.x + h.box_offset[At(h, c.y, c.x, 2, 1)];
    const double bh = std::max(0.0f, h.box_scale[At(h, c.y, c.x, 2, 0)]),
                 bw = std::max(0.0f, h.box_scale[At(h, c.y, c.x, 2, 1)]);
    c.y0 = std::clamp(cy - 0.5 * bh, 0.0, static_cast<double>(rows));
    c.y1 = std::clamp(cy + 0.5 * bh, 0.0, static_cast<double>(rows));
    c.x0 = std::clamp(cx - 0.5 * bw, 0.0, static_cast<double>(cols));
    c.x1 = std::clamp(cx + 0.5 * bw, 0.0, static_cast<double>(cols));
  } else {
    c.y0 = c.x0 = 0;
    c.y1 = rows, c.x1 = cols;
  }
}

/// Steps 3 and 4's heatmap: keypoint k's, weighted by the distance to a centre's regressed
/// keypoint and masked to its box.
struct WeightedHeatmap {
  const MoveNetHeads& h;
  double denominator;  // distance_sigma_factor x min(rows, cols)

  double operator()(const Centre& c, int y, int x, int k) const {
    if (y < c.y0 || y >= c.y1 || x < c.x0 || x >= c.x1) return 0.0;
    const double dy = y - c.regressed(0, k), dx = x - c.regressed(1, k);
    return h.keypoint_heatmap[At(h, y, x, kKeypoints, k)] * std::exp(-(dy * dy + dx * dx) / denominator);
  }
};

/// Step 3: each keypoint's cell (y, x), the argmax of the weighted heatmap of `centre` (first
/// maximum in row-major order).
Eigen::Matrix<int, 2, kKeypoints> KeypointCells(const WeightedHeatmap& weighted, const Centre& centre) {
  Eigen::Matrix<int, 2, kKeypoints> cells;
  for (int k = 0; k < kKeypoints; ++k) {
    double best = -1;
    for (int y = 0; y < weighted.h.rows; ++y) {
      for (int x = 0; x < weighted.h.cols; ++x) {
        const double v = weighted(centre, y, x, k);
        if (v > best) best = v, cells(0, k) = y, cells(1, k) = x;
      }
    }
  }
  return cells;
}

/// Step 4: the person at `centre` with keypoints at `cells` refined by the offset head, each
/// scored by the weighted heatmap of all `centres` there.
MoveNetPerson ScorePerson(const WeightedHeatmap& weighted, const std::vector<Centre>& centres, const Centre& centre,
                          const Eigen::Matrix<int, 2, kKeypoints>& cells, const MoveNetDecoderOptions& options) {
  const MoveNetHeads& h = weighted.h;
  MoveNetPerson person;
  person.center_score = centre.score;
  double sum = 0;
  int counted = 0;
  for (int k = 0; k < kKeypoints; ++k) {
    const int y = cells(0, k), x = cells(1, k);
    double score = 0;
    for (const Centre& other : centres) score = std::max(score, weighted(other, y, x, k));
    const double py = y + h.keypoint_offset[At(h, y, x, 34, 2 * k)],
                 px = x + h.keypoint_offset[At(h, y, x, 34, 2 * k + 1)];
    person.keypoints.col(k) << px * h.stride, py * h.stride, score;
    if (score > options.keypoint_score_floor) sum += score, ++counted;
  }
  person.score = person.center_score * (counted > 0 ? sum / counted : 0.0);
  person.box << centre.x0 * h.stride, centre.y0 * h.stride, centre.x1 * h.stride, centre.y1 * h.stride;
  return person;
}

}  // namespace

void MoveNetDecoderOptions::Validate() const {
  const auto require = [](bool ok, const char* field) {
    if (!ok) throw std::invalid_argument(std::string("MoveNetDecoderOptions.") + field + " is out of range");
  };
  require(max_people >= 1, "max_people (>= 1)");
  require(peak_window >= 1 && peak_window % 2 == 1, "peak_window (odd, >= 1)");
  require(distance_sigma_factor > 0, "distance_sigma_factor (> 0)");
  require(keypoint_score_floor >= 0 && keypoint_score_floor < 1, "keypoint_score_floor (in [0, 1))");
  require(min_person_score >= 0 && min_person_score <= 1, "min_person_score (in [0, 1])");
}

std::vector<MoveNetPerson> DecodeMoveNet(const MoveNetHeads& h, const MoveNetDecoderOptions& options) {
  options.Validate();
  CheckHeads(h);
  std::vector<Centre> centres = FindCentres(h, options);
  for (Centre& c : centres) RegressAtCentre(h, !h.box_scale.empty(), &c);

  const WeightedHeatmap weighted{h, options.distance_sigma_factor * std::min(h.rows, h.cols)};
  std::vector<Eigen::Matrix<int, 2, kKeypoints>> cells(centres.size());
  for (size_t p = 0; p < centres.size(); ++p) cells[p] = KeypointCells(weighted, centres[p]);

  std::vector<MoveNetPerson> people;
  for (size_t p = 0; p < centres.size(); ++p) {
    MoveNetPerson person = ScorePerson(weighted, centres, centres[p], cells[p], options);
    if (person.score >= options.min_person_score) people.push_back(std::move(person));
  }
  return people;
}

}  // namespace tcap
