#include "synthetic/synthetic_part_backends.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

PixelBox Jitter(const PixelBox& b, double amount, SyntheticRng& rng) {
  const double s = 1.0 + amount * rng.Gaussian();
  const double w = b.width * s, h = b.height * s;
  return {b.x + 0.5 * (b.width - w) + amount * b.width * rng.Gaussian(),
          b.y + 0.5 * (b.height - h) + amount * b.height * rng.Gaussian(), w, h};
}

uint64_t BoxHash(const PixelBox& b) {
  return static_cast<uint64_t>(std::llround(b.x * 8)) * 73856093ULL ^ static_cast<uint64_t>(std::llround(b.y * 8)) * 19349663ULL ^
         static_cast<uint64_t>(std::llround(b.width * 8)) * 83492791ULL ^ static_cast<uint64_t>(std::llround(b.height * 8));
}

}  // namespace

void SyntheticHandDetectorErrors::Validate() const {
  const auto unit = [](double v) { return v >= 0 && v <= 1; };
  if (!unit(miss_rate) || !unit(duplicate_rate) || !unit(merge_rate) || !(box_jitter >= 0 && box_jitter < 0.5)) {
    throw std::invalid_argument("SyntheticHandDetectorErrors: rates must be in [0, 1] and box_jitter in [0, 0.5)");
  }
}

SyntheticPartScene::SyntheticPartScene(PartDetectorErrorModel errors, SyntheticHandDetectorErrors detector, uint64_t seed)
    : errors_(errors), detector_(detector), seed_(seed) {
  errors_.Validate();
  detector_.Validate();
}

void SyntheticPartScene::SetView(int frame, int view, const std::vector<PartInView>* parts) {
  frame_ = frame;
  view_ = view;
  parts_ = parts;
}

const std::vector<PartInView>& SyntheticPartScene::parts() const {
  if (!parts_) throw std::logic_error("SyntheticPartScene: SetView() was not called");
  return *parts_;
}

SyntheticRng SyntheticPartScene::RngFor(const PixelBox& crop, uint64_t salt) const {
  return SyntheticRng(MixSeed(MixSeed(MixSeed(seed_, static_cast<uint64_t>(frame_) * 1024 + view_), salt), BoxHash(crop)));
}

int SyntheticPartScene::Dominant(const PixelBox& crop, bool faces) const {
  int best = -1;
  double best_score = 0.0;
  const auto& all = parts();
  for (size_t i = 0; i < all.size(); ++i) {
    const PartInView& p = all[i];
    if ((p.part == BodyPart::kFace) != faces || p.visible_count == 0) continue;
    const double iou = IntersectionOverUnion(crop, p.box);
    const double score = iou * p.visible_count / static_cast<double>(p.world.cols());
    if (score > best_score) best = static_cast<int>(i), best_score = score;
  }
  return best_score > 0.02 ? best : -1;
}

std::vector<DetectedBox> SyntheticHandDetector::Detect(const ViewFrame&, const PixelBox& roi) {
  SyntheticRng rng = scene_.RngFor(roi, 1);
  const SyntheticHandDetectorErrors& e = scene_.detector_errors();
  std::vector<DetectedBox> out;
  std::vector<PixelBox> found;
  for (const PartInView& p : scene_.parts()) {
    if (p.part == BodyPart::kFace || !p.detectable) continue;
    if (IntersectionArea(p.box, roi) < 0.5 * p.box.Area()) continue;
    if (rng.Bernoulli(e.miss_rate)) continue;
    found.push_back(p.box);
    out.push_back({Jitter(p.box, e.box_jitter, rng), rng.Uniform(0.5, 0.95), std::nullopt});
    if (rng.Bernoulli(e.duplicate_rate)) {
      PixelBox shifted = Jitter(p.box, e.box_jitter, rng);
      shifted.x += 0.15 * p.box.width;
      out.push_back({shifted, rng.Uniform(0.3, 0.7), std::nullopt});
    }
  }
  for (size_t a = 0; a < found.size(); ++a) {
    for (size_t b = a + 1; b < found.size(); ++b) {
      if (IntersectionOverUnion(found[a], found[b]) <= 0.02 || !rng.Bernoulli(e.merge_rate)) continue;
      const double x0 = std::min(found[a].x, found[b].x), y0 = std::min(found[a].y, found[b].y);
      const double x1 = std::max(found[a].x + found[a].width, found[b].x + found[b].width);
      const double y1 = std::max(found[a].y + found[a].height, found[b].y + found[b].height);
      out.push_back({{x0, y0, x1 - x0, y1 - y0}, rng.Uniform(0.4, 0.8), std::nullopt});
    }
  }
  return out;
}

Eigen::Matrix3Xd SyntheticHandKeypoints::Detect(const ViewFrame&, const PixelBox& crop) {
  const int dominant = scene_.Dominant(crop, false);
  if (dominant < 0) return Eigen::Matrix3Xd::Zero(3, 21);
  SyntheticRng rng = scene_.RngFor(crop, 2);
  return SimulatePartKeypoints(scene_.parts()[dominant], crop, scene_.errors(), rng);
}

HandRegression SyntheticHandRegressor::Regress(const ViewFrame&, const PixelBox& crop, BodyPart side) {
  const int dominant = scene_.Dominant(crop, false);
  if (dominant < 0) return HandRegression{};
  SyntheticRng rng = scene_.RngFor(crop, 3 + static_cast<uint64_t>(side));
  return SimulateHandRegression(scene_.parts()[dominant], side, scene_.errors(), rng);
}

std::optional<FaceDetection> SyntheticFaceLandmarks::Detect(const ViewFrame&, const PixelBox& roi) {
  const int dominant = scene_.Dominant(roi, true);
  if (dominant < 0 || !scene_.parts()[dominant].detectable) return std::nullopt;
  const PartInView& face = scene_.parts()[dominant];
  SyntheticRng rng = scene_.RngFor(roi, 7);
  return FaceDetection{face.box, SimulatePartKeypoints(face, face.box, scene_.errors(), rng)};
}

}  // namespace tcap
