#include "synthetic/total_world.h"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/render/label_renderer.h"
#include "common/skeleton/body25.h"
#include "common/skeleton/layout.h"
#include "synthetic/random.h"

namespace tcap {
namespace {

void Require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("TotalWorldOptions.") + field + ": " + what);
}

TotalScenario ScenarioFor(const TotalWorldOptions& o) {
  o.Validate();
  return MakeTotalScenario(o.scenario, o.seed);
}

std::vector<Camera> RigFor(const TotalWorldOptions& o, const TotalScenario& s) {
  CircularRigOptions rig = o.rig;
  if (rig.camera_count == 0) rig.camera_count = s.camera_count;
  if (s.rig_radius > 0) rig.radius = s.rig_radius;
  if (s.focal_px > 0) rig.focal_px = s.focal_px;
  return MakeCircularRig(rig);
}

using body25::kLWrist;
using body25::kRWrist;

/// The BODY_25 detector on every view of the true bodies.
LabelledDetections DetectBodies(const std::vector<Camera>& cameras, const std::vector<TotalTruth>& truth,
                                const DetectorErrorModel& errors, uint64_t seed) {
  std::vector<Eigen::Matrix3Xd> body25(truth.size());
  for (size_t p = 0; p < truth.size(); ++p) body25[p] = truth[p].body25;
  return SimulateDetections(cameras, Body25Layout(), body25, errors, seed);
}

/// Person p's truth as the part detectors read it: pointers into `truth`, `posed` and `bias`.
PartTruth PartTruthOf(int p, const TotalTruth& truth, const PosedBody& posed,
                      const std::array<Eigen::Matrix<double, 45, 1>, 2>& bias) {
  PartTruth part_truth;
  part_truth.label = p;
  part_truth.params = &truth.params;
  part_truth.posed = &posed;
  part_truth.hand[0] = &truth.left_hand;
  part_truth.hand[1] = &truth.right_hand;
  part_truth.face = &truth.face68;
  part_truth.regression_bias[0] = &bias[0];
  part_truth.regression_bias[1] = &bias[1];
  return part_truth;
}

/// The body detector's wrist of person p on the side of `hand` in view v, if it found one (for xi).
std::optional<Eigen::Vector2d> DetectedWrist(const TotalFrame& frame, int v, int p, BodyPart hand) {
  const int joint = hand == BodyPart::kLeftHand ? kLWrist : kRWrist;
  std::optional<Eigen::Vector2d> wrist;
  const auto& owners = frame.candidate_person[v][joint];
  for (size_t c = 0; c < owners.size(); ++c) {
    if (owners[c] == p) wrist = frame.detections[v].candidates[joint][c].pixel;
  }
  return wrist;
}

/// Person p's hands and face as view v sees them (appended to the frame's view_parts[v]),
/// and what the part detectors report of them (appended to its parts).
void ObserveParts(const BodyModel& model, const Camera& camera, int v, const LabelImage& image, int p,
                  const PartTruth& truth, const PartDetectorErrorModel& errors, SyntheticRng& rng, TotalFrame* frame) {
  for (const BodyPart part : {BodyPart::kLeftHand, BodyPart::kRightHand, BodyPart::kFace}) {
    frame->view_parts[v].push_back(ObservePart(camera, image, truth, part, errors));
    const PartInView& seen = frame->view_parts[v].back();
    std::optional<PartObservation> observation;
    if (part == BodyPart::kFace) {
      observation = DetectFace(v, seen, errors, rng);
    } else {
      observation = DetectHand(model, camera, v, seen, DetectedWrist(*frame, v, p, part), errors, rng);
    }
    if (observation) {
      observation->person_id = p;
      frame->parts.push_back(std::move(*observation));
    }
  }
}

}  // namespace

CircularRigOptions TotalWorldOptions::DefaultRig() {
  CircularRigOptions rig;
  rig.camera_count = 0;
  rig.look_at = Eigen::Vector3d(0, 0, 1.1);
  rig.image_width = 1280;
  rig.image_height = 960;
  rig.focal_px = 1150.0;
  return rig;
}

void TotalWorldOptions::Validate() const {
  Require(rig.camera_count >= 0 && rig.camera_count <= 64, "rig.camera_count", "must be 0..64");
  Require(frame_count >= 1, "frame_count", "must be >= 1");
  Require(fps > 0, "fps", "must be > 0");
  Require(rig.radius >= 3.0, "rig.radius", "must be >= 3 m (people stand up to 2 m from the centre)");
  Require(rig.height > 0 && rig.look_at.z() > 0, "rig.height", "heights must be > 0");
  Require(rig.image_width > 0 && rig.image_height > 0 && rig.focal_px > 0, "rig.image_width",
          "image size and focal must be > 0");
  Require(render_scale > 0 && render_scale <= 1, "render_scale", "must be in (0, 1]");
  body_errors.Validate();
  part_errors.Validate();
}

TotalWorld::TotalWorld(const BodyModel& model, const TotalWorldOptions& options)
    : model_(model),
      options_(options),
      scenario_(ScenarioFor(options)),
      cameras_(RigFor(options, scenario_)),
      motion_(model, scenario_, options.frame_count, options.fps) {
  SyntheticRng rng(MixSeed(options.seed, 0xb1a5));
  regression_bias_.resize(motion_.person_count());
  for (auto& person : regression_bias_) {
    for (auto& hand : person) {
      for (int i = 0; i < 45; ++i) hand(i) = options.part_errors.regression_bias_rad * rng.Gaussian();
    }
  }
}

std::vector<TotalTruth> TotalWorld::Truth(int t) const {
  if (t < 0 || t >= frame_count()) throw std::out_of_range("TotalWorld::Truth: frame " + std::to_string(t));
  std::vector<TotalTruth> truth(person_count());
  const ModelKeypoints& k = model_.keypoints();
  for (int p = 0; p < person_count(); ++p) {
    TotalTruth& o = truth[p];
    o.id = p;
    o.params = motion_.Params(p, t);
    o.body25 = model_.Points(o.params, k.body25);
    o.left_hand = model_.Points(o.params, k.left_hand);
    o.right_hand = model_.Points(o.params, k.right_hand);
    o.face68 = model_.Points(o.params, k.face68);
  }
  return truth;
}

TotalFrame TotalWorld::Frame(int t) const {
  TotalFrame frame;
  frame.index = t;
  frame.time = t / options_.fps;
  frame.truth = Truth(t);
  const int people = person_count();
  LabelledDetections body = DetectBodies(cameras_, frame.truth, options_.body_errors,
                                         MixSeed(options_.seed, 0x10000 + static_cast<uint64_t>(t)));
  frame.detections = std::move(body.detections);
  frame.candidate_person = std::move(body.owner);

  std::vector<PosedBody> posed(people);
  std::vector<RenderMesh> meshes(people);
  for (int p = 0; p < people; ++p) {
    posed[p] = model_.Pose(frame.truth[p].params, true);
    meshes[p] = {p, &posed[p].vertices, &model_.data().faces};
  }
  RenderOptions render;
  render.scale = options_.render_scale;
  LabelImage image;
  frame.view_parts.resize(cameras_.size());
  for (int v = 0; v < static_cast<int>(cameras_.size()); ++v) {
    const Camera& camera = cameras_[v];
    RenderLabels(camera, meshes, render, &image);
    for (int p = 0; p < people; ++p) {
      const PartTruth truth = PartTruthOf(p, frame.truth[p], posed[p], regression_bias_[p]);
      SyntheticRng rng(MixSeed(MixSeed(options_.seed, 0x20000 + static_cast<uint64_t>(t)), 97 * v + p));
      ObserveParts(model_, camera, v, image, p, truth, options_.part_errors, rng, &frame);
    }
  }
  return frame;
}

}  // namespace tcap
