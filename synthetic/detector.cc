#include "synthetic/detector.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "synthetic/random.h"

namespace tcap {
namespace {

// Score ranges of the error model (file comment of detector.h).
constexpr double kTrueScoreMin = 0.5, kTrueScoreMax = 0.95;
constexpr double kFalseScoreMin = 0.15, kFalseScoreMax = 0.5;
constexpr double kPafTrueMin = 0.6, kPafTrueMax = 0.95;
constexpr double kPafConfusedMin = 0.3, kPafConfusedMax = 0.7;

void Check(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("DetectorErrorModel.") + field + ": " + what);
}

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }

// mirror[j] = the joint with the opposite side prefix ("LElbow" <-> "RElbow"), or j.
std::vector<int> MirrorMap(const SkeletonLayout& layout) {
  std::vector<int> mirror(layout.joint_count());
  for (int j = 0; j < layout.joint_count(); ++j) {
    mirror[j] = j;
    const std::string& name = layout.joint_names[j];
    if (name.size() < 2 || (name[0] != 'L' && name[0] != 'R') || !std::isupper(static_cast<unsigned char>(name[1])))
      continue;
    std::string mirrored = name;
    mirrored[0] = name[0] == 'L' ? 'R' : 'L';
    const int other = layout.JointIndex(mirrored);
    if (other >= 0) mirror[j] = other;
  }
  return mirror;
}

// What of a person can hide other people's joints: the bones as segments, and the torso
// (shoulders and hips) as a filled quadrilateral, since a joint seen through the middle
// of a trunk is hidden although it is far from every bone.
struct Occluders {
  std::vector<std::pair<int, int>> segments;
  std::vector<std::array<int, 3>> triangles;
};

Occluders MakeOccluders(const SkeletonLayout& layout) {
  Occluders o;
  for (int j = 0; j < layout.joint_count(); ++j)
    if (layout.parents[j] >= 0) o.segments.emplace_back(j, layout.parents[j]);
  const int rs = layout.JointIndex("RShoulder"), ls = layout.JointIndex("LShoulder");
  const int rh = layout.JointIndex("RHip"), lh = layout.JointIndex("LHip");
  if (rs >= 0 && ls >= 0 && rh >= 0 && lh >= 0) {
    o.segments.emplace_back(rs, rh);  // the torso sides
    o.segments.emplace_back(ls, lh);
    o.triangles.push_back({rs, ls, lh});
    o.triangles.push_back({rs, lh, rh});
  }
  return o;
}

// One person's joints as seen by one camera.
struct ViewOfPerson {
  Eigen::Matrix2Xd pixel;
  Eigen::VectorXd depth;
  std::vector<char> projected;  // in front of the camera
  std::vector<char> visible;    // projected and inside the image
  // Image bounding box of the projected joints: lets the occlusion test skip people far
  // away in the image without looking at their segments.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
};

ViewOfPerson Look(const Camera& camera, const Eigen::Matrix3Xd& joints) {
  const int n = static_cast<int>(joints.cols());
  ViewOfPerson v{Eigen::Matrix2Xd::Zero(2, n), Eigen::VectorXd::Zero(n), std::vector<char>(n, 0),
                 std::vector<char>(n, 0)};
  for (int j = 0; j < n; ++j) {
    Eigen::Vector2d px;
    v.depth[j] = camera.Depth(joints.col(j));
    if (!camera.Project(joints.col(j), &px)) continue;
    v.pixel.col(j) = px;
    v.projected[j] = 1;
    v.visible[j] = camera.InImage(px) ? 1 : 0;
    v.lo = v.lo.cwiseMin(px);
    v.hi = v.hi.cwiseMax(px);
  }
  return v;
}

// Barycentric coordinates of x in triangle (a, b, c); false when degenerate.
bool Barycentric(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c, Eigen::Vector3d* w) {
  const Eigen::Vector2d u = b - a, v = c - a, d = x - a;
  const double det = u.x() * v.y() - u.y() * v.x();
  if (std::abs(det) < 1e-9) return false;
  const double s = (d.x() * v.y() - d.y() * v.x()) / det;
  const double t = (u.x() * d.y() - u.y() * d.x()) / det;
  *w = Eigen::Vector3d(1.0 - s - t, s, t);
  return true;
}

// Is joint j of person p hidden by a nearer part of another person in this view?
bool Occluded(const std::vector<ViewOfPerson>& views, int p, int j, const Occluders& occluders,
              const DetectorErrorModel& m) {
  const Eigen::Vector2d x = views[p].pixel.col(j);
  const double limit = views[p].depth[j] - m.occlusion_depth_margin;
  const double r2 = m.occlusion_radius_px * m.occlusion_radius_px;
  for (size_t q = 0; q < views.size(); ++q) {
    if (static_cast<int>(q) == p) continue;
    const ViewOfPerson& o = views[q];
    if ((x.array() < o.lo.array() - m.occlusion_radius_px).any() ||
        (x.array() > o.hi.array() + m.occlusion_radius_px).any())
      continue;
    for (const auto& [a, b] : occluders.segments) {
      if (!o.projected[a] || !o.projected[b]) continue;
      const Eigen::Vector2d pa = o.pixel.col(a), ab = o.pixel.col(b) - pa;
      const double len2 = ab.squaredNorm();
      const double s = len2 > 1e-12 ? std::clamp((x - pa).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((pa + s * ab - x).squaredNorm() > r2) continue;
      if ((1.0 - s) * o.depth[a] + s * o.depth[b] < limit) return true;
    }
    for (const auto& tri : occluders.triangles) {
      if (!o.projected[tri[0]] || !o.projected[tri[1]] || !o.projected[tri[2]]) continue;
      Eigen::Vector3d w;
      if (!Barycentric(x, o.pixel.col(tri[0]), o.pixel.col(tri[1]), o.pixel.col(tri[2]), &w) || w.minCoeff() < 0)
        continue;
      if (w[0] * o.depth[tri[0]] + w[1] * o.depth[tri[1]] + w[2] * o.depth[tri[2]] < limit) return true;
    }
  }
  return false;
}

/// One camera's view of the scene: every person's projected joints, and the true joint that
/// person p's detection labelled `label` shows (`source[p][label]`; a left/right flip swaps sides).
struct ViewScene {
  std::vector<ViewOfPerson> views;
  std::vector<std::vector<int>> source;
  /// hidden[p][label]: the joint was visible but missed because another person hid it.
  std::vector<std::vector<bool>> hidden;

  /// 2D distance between the joints two people's detections label `label` (true
  /// positions, so confusion does not depend on whether the joint was detected).
  double LabelledDistance(int p, int q, int label) const {
    const int jp = source[p][label], jq = source[q][label];
    if (!views[p].projected[jp] || !views[q].projected[jq]) return std::numeric_limits<double>::infinity();
    return (views[p].pixel.col(jp) - views[q].pixel.col(jq)).norm();
  }
};

/// Projects everybody into `camera` and draws each person's left/right flip.
ViewScene LookAtScene(const Camera& camera, const std::vector<Eigen::Matrix3Xd>& people, const std::vector<int>& mirror,
                      const DetectorErrorModel& model, SyntheticRng& rng) {
  const int P = static_cast<int>(people.size()), J = static_cast<int>(mirror.size());
  ViewScene scene;
  scene.views.reserve(P);
  for (const Eigen::Matrix3Xd& joints : people) scene.views.push_back(Look(camera, joints));
  scene.source.assign(P, std::vector<int>(J));
  scene.hidden.assign(P, std::vector<bool>(J, false));
  for (int p = 0; p < P; ++p) {
    const bool flip = model.left_right_flip_rate > 0 && rng.Bernoulli(model.left_right_flip_rate);
    for (int j = 0; j < J; ++j) scene.source[p][j] = flip ? mirror[j] : j;
  }
  return scene;
}

/// Appends a candidate labelled `label` for every person whose labelled joint is visible,
/// unless missed (hidden by another person, or by chance); pixels get noise and scores.
void AddTrueCandidates(ViewScene& scene, const Camera& cam, int label, const Occluders& occluders,
                       const DetectorErrorModel& model, SyntheticRng& rng, std::vector<JointCandidate>* cands,
                       std::vector<int>* owner) {
  for (int p = 0; p < static_cast<int>(scene.views.size()); ++p) {
    const int j = scene.source[p][label];
    if (!scene.views[p].visible[j]) continue;
    if (model.occlusion_miss_rate > 0 && Occluded(scene.views, p, j, occluders, model) &&
        rng.Bernoulli(model.occlusion_miss_rate)) {
      scene.hidden[p][label] = true;
      continue;
    }
    if (rng.Bernoulli(model.miss_rate)) continue;
    JointCandidate cand;
    cand.pixel = scene.views[p].pixel.col(j);
    if (model.pixel_noise_sigma > 0) {
      cand.pixel.x() += model.pixel_noise_sigma * rng.Gaussian();
      cand.pixel.y() += model.pixel_noise_sigma * rng.Gaussian();
      cand.pixel.x() = std::clamp(cand.pixel.x(), 0.0, cam.width() - 1.0);
      cand.pixel.y() = std::clamp(cand.pixel.y(), 0.0, cam.height() - 1.0);
    }
    cand.score = rng.Uniform(kTrueScoreMin, kTrueScoreMax);
    cands->push_back(cand);
    owner->push_back(p);
  }
}

/// Appends a Poisson number of false positives (owner -1), uniform over the image.
void AddFalsePositives(const Camera& cam, const DetectorErrorModel& model, SyntheticRng& rng,
                       std::vector<JointCandidate>* cands, std::vector<int>* owner) {
  for (int k = rng.Poisson(model.false_positive_rate); k > 0; --k) {
    JointCandidate cand;
    cand.pixel = Eigen::Vector2d(rng.Uniform(0.0, cam.width() - 1.0), rng.Uniform(0.0, cam.height() - 1.0));
    cand.score = rng.Uniform(kFalseScoreMin, kFalseScoreMax);
    cands->push_back(cand);
    owner->push_back(-1);
  }
}

/// Fisher-Yates over the candidates and their owners together: candidate order must carry
/// no information about identity.
void Shuffle(SyntheticRng& rng, std::vector<JointCandidate>* cands, std::vector<int>* owner) {
  for (int i = static_cast<int>(cands->size()) - 1; i > 0; --i) {
    const int k = rng.Below(i + 1);
    std::swap((*cands)[i], (*cands)[k]);
    std::swap((*owner)[i], (*owner)[k]);
  }
}

/// Whether person `from`'s limb that ends in its hidden joint `lost` is continued onto
/// person `onto`'s joint `lost` (hidden_limb_takeover_rate; file comment of detector.h).
bool TakesOverHiddenLimb(const ViewScene& scene, int from, int onto, int lost, const DetectorErrorModel& model,
                         SyntheticRng& rng) {
  return model.hidden_limb_takeover_rate > 0 && scene.hidden[from][lost] &&
         scene.LabelledDistance(from, onto, lost) < model.paf_confusion_distance_px &&
         rng.Bernoulli(model.hidden_limb_takeover_rate);
}

/// The PAF scores of every limb: high between one person's candidates (and where a hidden
/// limb is continued onto somebody else), medium between two people's whose joints lie
/// closer than the confusion distance, 0 otherwise.
void ScorePafs(const ViewScene& scene, const SkeletonLayout& layout, const std::vector<std::vector<int>>& owner,
               const DetectorErrorModel& model, SyntheticRng& rng, std::vector<Eigen::MatrixXd>* pafs) {
  for (int k = 0; k < layout.limb_count(); ++k) {
    const auto [A, B] = layout.limbs[k];
    const std::vector<int>& rows = owner[A];
    const std::vector<int>& cols = owner[B];
    Eigen::MatrixXd& paf = (*pafs)[k];
    paf = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
    for (size_t a = 0; a < rows.size(); ++a) {
      for (size_t b = 0; b < cols.size(); ++b) {
        const int pa = rows[a], pb = cols[b];
        if (pa < 0 || pb < 0) continue;
        if (pa == pb || TakesOverHiddenLimb(scene, pa, pb, B, model, rng) ||
            TakesOverHiddenLimb(scene, pb, pa, A, model, rng)) {
          paf(a, b) = rng.Uniform(kPafTrueMin, kPafTrueMax);
        } else if (scene.LabelledDistance(pa, pb, A) < model.paf_confusion_distance_px ||
                   scene.LabelledDistance(pa, pb, B) < model.paf_confusion_distance_px) {
          paf(a, b) = rng.Uniform(kPafConfusedMin, kPafConfusedMax);
        }
      }
    }
  }
}

/// @throws std::invalid_argument unless every person has J finite joints.
void CheckPeople(const std::vector<Eigen::Matrix3Xd>& people, int J) {
  for (size_t p = 0; p < people.size(); ++p)
    if (people[p].cols() != J || !people[p].allFinite())
      throw std::invalid_argument("SimulateDetections: person " + std::to_string(p) + " must have " +
                                  std::to_string(J) + " finite joints");
}

}  // namespace

void DetectorErrorModel::Validate() const {
  Check(std::isfinite(pixel_noise_sigma) && pixel_noise_sigma >= 0, "pixel_noise_sigma", "must be >= 0");
  Check(IsProbability(miss_rate), "miss_rate", "must lie in [0, 1]");
  Check(std::isfinite(false_positive_rate) && false_positive_rate >= 0 && false_positive_rate <= 20,
        "false_positive_rate", "must lie in [0, 20]");
  Check(std::isfinite(paf_confusion_distance_px) && paf_confusion_distance_px >= 0, "paf_confusion_distance_px",
        "must be >= 0");
  Check(std::isfinite(occlusion_radius_px) && occlusion_radius_px >= 0, "occlusion_radius_px", "must be >= 0");
  Check(std::isfinite(occlusion_depth_margin) && occlusion_depth_margin >= 0, "occlusion_depth_margin",
        "must be >= 0");
  Check(IsProbability(occlusion_miss_rate), "occlusion_miss_rate", "must lie in [0, 1]");
  Check(IsProbability(left_right_flip_rate), "left_right_flip_rate", "must lie in [0, 1]");
  Check(IsProbability(hidden_limb_takeover_rate), "hidden_limb_takeover_rate", "must lie in [0, 1]");
}

LabelledDetections SimulateDetections(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                                      const std::vector<Eigen::Matrix3Xd>& people, const DetectorErrorModel& model,
                                      uint64_t seed) {
  LabelledDetections out;
  out.detections.resize(cameras.size());
  out.owner.resize(cameras.size());
  for (size_t c = 0; c < cameras.size(); ++c)
    out.detections[c] = SimulateViewDetections(cameras, static_cast<int>(c), layout, people, model, seed, &out.owner[c]);
  return out;
}

ViewDetections SimulateViewDetections(const std::vector<Camera>& cameras, int camera, const SkeletonLayout& layout,
                                      const std::vector<Eigen::Matrix3Xd>& people, const DetectorErrorModel& model,
                                      uint64_t seed, std::vector<std::vector<int>>* owner_out) {
  model.Validate();
  const int J = layout.joint_count(), L = layout.limb_count();
  CheckPeople(people, J);
  if (camera < 0 || camera >= static_cast<int>(cameras.size()))
    throw std::invalid_argument("SimulateViewDetections: camera " + std::to_string(camera) + " outside the rig");
  const std::vector<int> mirror = MirrorMap(layout);
  const Occluders occluders = MakeOccluders(layout);
  const Camera& cam = cameras[static_cast<size_t>(camera)];
  SyntheticRng rng(MixSeed(seed, static_cast<uint64_t>(camera)));  // per camera: views do not depend on each other
  ViewScene scene = LookAtScene(cam, people, mirror, model, rng);
  ViewDetections view = ViewDetections::Empty(J, L);
  std::vector<std::vector<int>> owner(J);
  for (int label = 0; label < J; ++label) {
    AddTrueCandidates(scene, cam, label, occluders, model, rng, &view.candidates[label], &owner[label]);
    AddFalsePositives(cam, model, rng, &view.candidates[label], &owner[label]);
    Shuffle(rng, &view.candidates[label], &owner[label]);
  }
  ScorePafs(scene, layout, owner, model, rng, &view.pafs);
  if (owner_out) *owner_out = std::move(owner);
  return view;
}

}  // namespace tcap
