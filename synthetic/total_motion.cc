#include "synthetic/total_motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/body_model/model_point_evaluator.h"
#include "common/geometry/rotation.h"
#include "synthetic/arm_ik.h"
#include "synthetic/hand_shapes.h"
#include "synthetic/random.h"

namespace tcap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRamp = 0.4;  // s to blend a gesture in and out

// BODY_25 indices of the foot keypoints (ankles, toes, heels).
constexpr int kFootKeypoints[] = {11, 14, 19, 20, 21, 22, 23, 24};

Eigen::Matrix3d Rx(double a) { return AxisAngleToMatrix(Eigen::Vector3d(a, 0, 0)); }
Eigen::Matrix3d Rz(double a) { return AxisAngleToMatrix(Eigen::Vector3d(0, 0, a)); }

double Smooth(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// Weight of a gesture at time t: 0 outside, 1 inside, smooth ramps at both ends.
double GestureWeight(const GestureSpan& g, double t) {
  return std::min(Smooth((t - g.start) / kRamp), Smooth((g.end - t) / kRamp));
}

struct BodyFrame {
  Eigen::Vector3d origin, left, up, forward;
  Eigen::Vector3d At(double x, double y, double z) const { return origin + x * left + y * up + z * forward; }
};

struct ArmGoal {
  Eigen::Vector3d target;
  Eigen::Matrix<double, 45, 1> hand;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  double weight = 0.0;
};

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("TotalMotion: " + what);
}

}  // namespace

const char* GestureName(Gesture gesture) {
  switch (gesture) {
    case Gesture::kWave: return "wave";
    case Gesture::kPoint: return "point";
    case Gesture::kCountFingers: return "count";
    case Gesture::kGrasp: return "grasp";
    case Gesture::kClap: return "clap";
    case Gesture::kHandshake: return "handshake";
    case Gesture::kCrossArms: return "cross";
    case Gesture::kTouchFace: return "touch-face";
    case Gesture::kHug: return "hug";
  }
  return "unknown";
}

std::vector<std::string> TotalScenarioNames() {
  return {"gestures", "interaction", "crowd", "handshake", "clap", "cross", "small", "hug", "enter"};
}

std::vector<std::string> HandScenarioNames() { return {"handshake", "clap", "cross", "small"}; }

namespace {

/// Draws the actors of one scenario: shapes and phases from the scenario's own random stream,
/// in the order the actors are made.
class ActorMaker {
 public:
  explicit ActorMaker(uint64_t seed) : rng_(MixSeed(seed, 0x70741)) {}

  /// A talking actor standing at (x, y), facing `partner` (-1: the rig centre).
  ActorScript operator()(double x, double y, int partner) {
    ActorScript a;
    for (int i = 0; i < 10; ++i) a.betas(i) = rng_.Uniform(-1.5, 1.5);
    a.path = {{0.0, Eigen::Vector2d(x, y)}};
    a.face_partner = partner;
    a.talking = true;
    a.phase = rng_.Uniform(0, 2 * kPi);
    return a;
  }

 private:
  SyntheticRng rng_;
};

using G = Gesture;

/// "gestures": two people waving, pointing, counting and grasping; one steps aside and back.
TotalScenario GesturesScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 6;
  s.actors = {actor(-0.75, 0.0, -1), actor(0.75, 0.3, -1)};
  s.actors[0].gestures = {{0.3, 2.3, G::kWave}, {2.6, 4.4, G::kPoint}, {4.8, 8.6, G::kCountFingers}, {8.9, 10.5, G::kGrasp}};
  s.actors[1].gestures = {{0.3, 2.9, G::kGrasp}, {3.2, 6.9, G::kCountFingers}, {7.2, 9.0, G::kWave}, {9.2, 10.5, G::kPoint}};
  // Person 1 steps aside and back while counting.
  s.actors[1].path = {{0.0, Eigen::Vector2d(0.75, 0.3)}, {4.0, Eigen::Vector2d(0.75, 0.3)},
                      {5.0, Eigen::Vector2d(0.55, -0.35)}, {7.5, Eigen::Vector2d(0.55, -0.35)},
                      {8.5, Eigen::Vector2d(0.75, 0.3)}};
  s.actors[1].path_period = 12.0;
  return s;
}

/// "interaction": one pair shaking hands, the other clapping and grasping.
TotalScenario InteractionScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 8;
  s.actors = {actor(-0.42, 0.8, 1), actor(0.42, 0.8, 0), actor(-0.6, -0.85, -1), actor(0.6, -0.85, -1)};
  s.actors[0].gestures = {{0.4, 3.6, G::kHandshake, 1}, {4.0, 5.6, G::kWave}, {6.0, 9.0, G::kHandshake, 1}};
  s.actors[1].gestures = {{0.4, 3.6, G::kHandshake, 0}, {4.0, 5.8, G::kCountFingers}, {6.0, 9.0, G::kHandshake, 0}};
  s.actors[2].gestures = {{0.3, 3.5, G::kClap}, {3.9, 6.0, G::kGrasp}, {6.4, 9.5, G::kClap}};
  s.actors[3].gestures = {{0.3, 2.5, G::kGrasp}, {2.8, 6.2, G::kClap}, {6.6, 8.4, G::kPoint}};
  return s;
}

/// "crowd": a ring of six around one, gestures in turn, a handshake, two people walking out and back.
TotalScenario CrowdScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 8;
  s.actors.push_back(actor(0.0, 0.0, -1));
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * kPi * i / 6 + 0.3;
    s.actors.push_back(actor(1.45 * std::cos(a), 1.45 * std::sin(a), -1));
  }
  // Persons 1 and 2 stand closer and shake hands; 5 and 6 walk out of the ring and back.
  s.actors[1].path[0].position = Eigen::Vector2d(1.2, 0.75);
  s.actors[2].path[0].position = Eigen::Vector2d(0.45, 1.35);
  s.actors[1].face_partner = 2;
  s.actors[2].face_partner = 1;
  s.actors[5].path = {{0.0, s.actors[5].path[0].position}, {2.0, 2.1 * s.actors[5].path[0].position.normalized()},
                      {5.0, 2.1 * s.actors[5].path[0].position.normalized()}};
  s.actors[5].path_period = 8.0;
  s.actors[6].path = {{0.0, s.actors[6].path[0].position}, {1.0, s.actors[6].path[0].position}, {4.0, Eigen::Vector2d(0.9, -1.9)}};
  s.actors[6].path_period = 7.0;
  const G cycle[] = {G::kWave, G::kCountFingers, G::kGrasp, G::kClap, G::kPoint};
  for (int p = 0; p < 7; ++p) {
    if (p == 1 || p == 2) {
      s.actors[p].gestures = {{0.5, 3.5, G::kHandshake, 3 - p}, {4.0, 6.0, cycle[p]}, {6.5, 9.5, G::kHandshake, 3 - p}};
      continue;
    }
    for (int k = 0; k < 4; ++k) s.actors[p].gestures.push_back({0.3 + 2.6 * k, 2.5 + 2.6 * k, cycle[(p + k) % 5]});
  }
  return s;
}

/// "handshake": two people shaking right hands almost all the time.
TotalScenario HandshakeScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 6;
  s.actors = {actor(-0.42, 0.2, 1), actor(0.42, 0.2, 0)};
  s.actors[0].gestures = {{0.2, 4.6, G::kHandshake, 1}, {5.0, 6.4, G::kWave}, {6.8, 11.0, G::kHandshake, 1}};
  s.actors[1].gestures = {{0.2, 4.6, G::kHandshake, 0}, {5.0, 6.4, G::kGrasp}, {6.8, 11.0, G::kHandshake, 0}};
  return s;
}

/// "clap": two people side by side, clapping and grasping.
TotalScenario ClapScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 6;
  s.actors = {actor(-0.375, 0.0, -1), actor(0.375, 0.0, -1)};
  s.actors[0].gestures = {{0.2, 4.0, G::kClap}, {4.3, 6.5, G::kGrasp}, {6.8, 11.0, G::kClap}};
  s.actors[1].gestures = {{0.2, 2.6, G::kGrasp}, {2.9, 7.5, G::kClap}, {7.8, 11.0, G::kGrasp}};
  return s;
}

/// "cross": two people face to face, crossing their arms and reaching next to each other's face.
TotalScenario CrossScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 6;
  s.actors = {actor(-0.4, 0.1, 1), actor(0.4, 0.1, 0)};
  s.actors[0].gestures = {{0.2, 3.0, G::kCrossArms}, {3.3, 6.0, G::kTouchFace, 1}, {6.3, 11.0, G::kCrossArms}};
  s.actors[1].gestures = {{0.2, 2.4, G::kTouchFace, 0}, {2.7, 6.5, G::kCrossArms}, {6.8, 11.0, G::kTouchFace, 0}};
  return s;
}

/// "hug": two people 0.4 m apart hugging between handshakes.
TotalScenario HugScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 6;
  s.actors = {actor(-0.2, 0.1, 1), actor(0.2, 0.1, 0)};
  s.actors[0].gestures = {{0.2, 3.8, G::kHug, 1}, {4.2, 5.4, G::kHandshake, 1}, {5.8, 11.0, G::kHug, 1}};
  s.actors[1].gestures = {{0.2, 3.8, G::kHug, 0}, {4.2, 5.4, G::kHandshake, 0}, {5.8, 11.0, G::kHug, 0}};
  return s;
}

/// "enter": Shelf's five cameras; a person walks in and stops beside another, reaches next
/// to their face across their crossed arms, then shakes hands; a third claps nearby.
TotalScenario EnterScene(ActorMaker& actor) {
  TotalScenario s;
  s.camera_count = 5;
  s.actors = {actor(0.0, 0.2, 1), actor(-0.45, 0.1, 0), actor(0.9, -0.6, -1)};
  s.actors[1].path = {{0.0, Eigen::Vector2d(-2.6, -1.0)}, {2.5, Eigen::Vector2d(-0.45, 0.1)}};
  s.actors[1].path_period = 1000.0;  // walks in once, then stays
  s.actors[0].gestures = {{0.3, 2.5, G::kGrasp}, {2.8, 5.5, G::kCrossArms}, {6.0, 9.0, G::kHandshake, 1}};
  s.actors[1].gestures = {{2.8, 5.5, G::kTouchFace, 0}, {6.0, 9.0, G::kHandshake, 0}};
  s.actors[2].gestures = {{0.3, 4.0, G::kClap}, {4.4, 6.0, G::kGrasp}, {6.4, 9.0, G::kClap}};
  return s;
}

/// "small": the "gestures" people on a far rig with a short lens, so hands are small.
TotalScenario SmallScene(uint64_t seed) {
  TotalScenario s = MakeTotalScenario("gestures", seed);
  s.rig_radius = 8.0;
  s.focal_px = 700.0;
  return s;
}

/// The error for a name MakeTotalScenario does not know, listing the ones it does.
std::invalid_argument UnknownScenario(const std::string& name) {
  std::string known;
  for (const std::string& n : TotalScenarioNames()) known += (known.empty() ? "" : ", ") + n;
  return std::invalid_argument("unknown total-capture scenario '" + name + "' (known: " + known + ")");
}

}  // namespace

TotalScenario MakeTotalScenario(const std::string& name, uint64_t seed) {
  ActorMaker actor(seed);
  TotalScenario s;
  if (name == "gestures") {
    s = GesturesScene(actor);
  } else if (name == "interaction") {
    s = InteractionScene(actor);
  } else if (name == "crowd") {
    s = CrowdScene(actor);
  } else if (name == "handshake") {
    s = HandshakeScene(actor);
  } else if (name == "clap") {
    s = ClapScene(actor);
  } else if (name == "cross") {
    s = CrossScene(actor);
  } else if (name == "hug") {
    s = HugScene(actor);
  } else if (name == "enter") {
    s = EnterScene(actor);
  } else if (name == "small") {
    s = SmallScene(seed);
  } else {
    throw UnknownScenario(name);
  }
  s.name = name;
  return s;
}

namespace {

/// Each actor's walk over the frames, facing its partner (or the rig centre) when standing.
std::vector<std::vector<BodyState>> IntegrateWalks(const TotalScenario& scenario, int frame_count, double fps) {
  const int n = static_cast<int>(scenario.actors.size());
  std::vector<FloorPath> paths;
  for (const ActorScript& a : scenario.actors) {
    Require(!a.path.empty(), "an actor has no floor path");
    paths.emplace_back(a.path, a.path_period);
  }
  const FloorPath centre({{0.0, Eigen::Vector2d::Zero()}}, 1000.0);
  std::vector<std::vector<BodyState>> states(n);
  for (int p = 0; p < n; ++p) {
    const int partner = scenario.actors[p].face_partner;
    Require(partner < n, "face_partner out of range");
    WalkStyle style;
    style.initial_gait_phase = scenario.actors[p].phase;
    style.head_phase = scenario.actors[p].phase;
    states[p] = IntegrateWalk(paths[p], style, frame_count, fps, partner >= 0 ? &paths[partner] : &centre);
  }
  return states;
}

/// Shoulder height above the soles of a body at rest (plus 7 cm of foot), the scale of its gestures.
double ShoulderHeight(const Eigen::Matrix3Xd& rest) {
  return rest(1, smplx::kLeftShoulder) - std::min(rest(1, smplx::kLeftAnkle), rest(1, smplx::kRightAnkle)) + 0.07;
}

/// Turns the model's (left, up, forward) axes onto the person's left, world z and heading;
/// returns that frame on the floor under the person.
BodyFrame FaceHeading(const BodyState& s, BodyModelParams* q) {
  const Eigen::Vector3d forward(std::cos(s.heading), std::sin(s.heading), 0), up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d left = up.cross(forward);
  Eigen::Matrix3d world_from_model;
  world_from_model << left, up, forward;
  q->pose.col(0) = MatrixToAxisAngle(world_from_model);
  return {Eigen::Vector3d(s.position.x(), s.position.y(), 0), left, up, forward};
}

/// Legs in the gait (right leg at phase phi, left at phi + pi), a gentle sway when standing,
/// and the spine, neck and head moving with it.
void PoseLegsAndHead(const ActorScript& a, const BodyState& s, double t, BodyModelParams* q) {
  const double A = s.gait_amplitude, phi = s.gait_phase;
  const double sway = 0.03 * std::sin(0.9 * t + a.phase);
  for (int side = 0; side < 2; ++side) {
    const double ph = phi + side * kPi;  // side 0 = right
    const int hip = side == 0 ? smplx::kRightHip : smplx::kLeftHip;
    const int knee = side == 0 ? smplx::kRightKnee : smplx::kLeftKnee;
    const int ankle = side == 0 ? smplx::kRightAnkle : smplx::kLeftAnkle;
    q->pose.col(hip) = Eigen::Vector3d(-0.4 * A * std::sin(ph) + sway, 0, 0);
    q->pose.col(knee) = Eigen::Vector3d(0.05 + 0.6 * A * std::max(0.0, std::sin(ph + 0.6)), 0, 0);
    q->pose.col(ankle) = Eigen::Vector3d(0.12 * A * std::sin(ph) - sway, 0, 0);
  }
  q->pose.col(smplx::kSpine1) = Eigen::Vector3d(-0.6 * sway, 0, 0);
  q->pose.col(smplx::kNeck) = Eigen::Vector3d(0.05 * std::sin(0.7 * t + a.phase), 0.5 * s.head_yaw, 0);
  q->pose.col(smplx::kHead) = Eigen::Vector3d(0.08 * std::sin(0.5 * t + 2 * a.phase), 0.5 * s.head_yaw, 0);
}

/// Relaxed arms and hands, swinging against the legs.
void PoseRelaxedArms(const BodyState& s, BodyModelParams* q) {
  const double A = s.gait_amplitude, phi = s.gait_phase;
  for (int side = 0; side < 2; ++side) {
    const bool is_left = side == 1;
    const double sign = is_left ? -1.0 : 1.0;  // arm down: about z by -1.25 (left), +1.25 (right)
    const double swing = -0.3 * A * std::sin(phi + (is_left ? 0.0 : kPi));
    q->pose.col(is_left ? smplx::kLeftShoulder : smplx::kRightShoulder) =
        MatrixToAxisAngle(Rx(swing) * Rz(sign * 1.25));
    q->pose.col(is_left ? smplx::kLeftElbow : smplx::kRightElbow) = Eigen::Vector3d(0, sign * 0.25, 0);
    q->SetJoints(is_left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, HandPose(RelaxedHand(), is_left));
  }
}

/// Talking: the jaw opens at syllable rate; expressions drift.
void PoseTalking(const ActorScript& a, double t, BodyModelParams* q) {
  const double syllable = 0.5 + 0.5 * std::sin(2 * kPi * 3.2 * t + a.phase);
  const double phrase = Smooth(0.5 + std::sin(2 * kPi * 0.25 * t + a.phase));
  q->pose.col(smplx::kJaw) = Eigen::Vector3d(0.03 + 0.2 * syllable * phrase, 0, 0);
  for (int e = 0; e < 10; ++e) q->expression(e) = 0.8 * std::sin(2 * kPi * (0.13 + 0.05 * e) * t + a.phase + e);
}

/// Translates the posed body over its floor point so that the lowest foot keypoint touches
/// the floor (1 cm below it: the sole, not the keypoint, rests there).
void StandOnFloor(const BodyState& s, const Eigen::Matrix3Xd& rest, ModelPointEvaluator& feet_eval, BodyModelParams* q) {
  q->transl = Eigen::Vector3d(s.position.x(), s.position.y(), 0) - rest.col(smplx::kPelvis) +
              Eigen::Vector3d(0, 0, rest(1, smplx::kPelvis));
  Eigen::Matrix3Xd keypoints;
  const auto x = q->ToVector();
  feet_eval.Evaluate(x.data(), &keypoints, nullptr);
  double lowest = keypoints(2, kFootKeypoints[0]);
  for (int k : kFootKeypoints) lowest = std::min(lowest, keypoints(2, k));
  q->transl.z() -= lowest - 0.01;
}

/// One person's body at time t before any gesture: shape, heading, gait, relaxed arms,
/// talking, standing on the floor. Returns its body frame; `*shoulder_height` is set.
BodyFrame PlaceBody(const BodyModel& model, const ActorScript& a, const BodyState& s, double t,
                    ModelPointEvaluator& feet_eval, BodyModelParams* q, double* shoulder_height) {
  q->betas = a.betas;
  const Eigen::Matrix3Xd rest = model.RestJoints(*q);
  *shoulder_height = ShoulderHeight(rest);
  const BodyFrame frame = FaceHeading(s, q);
  PoseLegsAndHead(a, s, t, q);
  PoseRelaxedArms(s, q);
  if (a.talking) PoseTalking(a, t, q);
  StandOnFloor(s, rest, feet_eval, q);
  return frame;
}

/// Where everybody of one frame stands: what the gestures reaching a partner aim at.
struct Placement {
  std::vector<BodyFrame> frames;
  std::vector<double> shoulder_height;
};

/// Sets the arm goals of one gesture at its weight: side 0 = right, 1 = left.
struct GoalSetter {
  ArmGoal* goals;
  double weight;
  void operator()(int side, const Eigen::Vector3d& target, const FingerFlexion& hand, const Eigen::Vector3d& wrist) const {
    goals[side] = {target, HandPose(hand, side == 1), wrist, weight};
  }
};

/// The partner of person p's gesture g, which must be somebody else.
int Partner(const GestureSpan& g, int p, const Placement& placed, const char* what) {
  const int n = static_cast<int>(placed.frames.size());
  Require(g.partner >= 0 && g.partner < n && g.partner != p, what);
  return g.partner;
}

/// The right hand next to the partner's cheek, at head height, on this person's right.
void TouchFace(const GestureSpan& g, int p, const Placement& placed, const GoalSetter& set) {
  const int other = Partner(g, p, placed, "a face touch needs a partner");
  const BodyFrame& b = placed.frames[p];
  const Eigen::Vector3d partner_head = placed.frames[other].origin + Eigen::Vector3d(0, 0, 1.12 * placed.shoulder_height[other]);
  const Eigen::Vector3d target = partner_head - 0.16 * (partner_head - b.origin).normalized().cwiseProduct(Eigen::Vector3d(1, 1, 0)) -
                                 0.08 * b.left;
  set(0, target, OpenHand(), Eigen::Vector3d(-1.0, 0, 0));
}

/// Hands on the partner's back, one high, one low; the partner faces this person.
void Hug(const GestureSpan& g, int p, const Placement& placed, const GoalSetter& set) {
  const int partner = Partner(g, p, placed, "a hug needs a partner");
  const BodyFrame& other = placed.frames[partner];
  const double h = placed.shoulder_height[partner];
  set(0, other.At(0.12, 0.85 * h, -0.14), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
  set(1, other.At(-0.1, 0.7 * h, -0.13), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
}

/// Each right hand reaches just short of the middle between the two people, from its own side.
void Handshake(const GestureSpan& g, int p, double u, const Placement& placed, const GoalSetter& set) {
  const int other = Partner(g, p, placed, "a handshake needs a partner");
  const BodyFrame& b = placed.frames[p];
  const double H = placed.shoulder_height[p];
  const Eigen::Vector3d middle = 0.5 * (b.origin + placed.frames[other].origin);
  const double height = 0.33 * (H + placed.shoulder_height[other]) + 0.03 * std::sin(2 * kPi * 2.0 * u);
  const Eigen::Vector3d target = middle + Eigen::Vector3d(0, 0, height) - 0.035 * b.forward - 0.03 * b.left;
  set(0, target, Blend(OpenHand(), Fist(), 0.5), Eigen::Vector3d(-1.2, 0, 0));
}

/// The arm goals of person p's gesture g, `u` s after it started.
void SetGestureGoals(const GestureSpan& g, int p, double u, const Placement& placed, const GoalSetter& set) {
  const BodyFrame& b = placed.frames[p];
  const double H = placed.shoulder_height[p];
  switch (g.gesture) {
    case Gesture::kWave:
      set(0, b.At(-0.32 + 0.1 * std::sin(2 * kPi * 1.6 * u), 1.12 * H, 0.12), OpenHand(),
          Eigen::Vector3d(0, 0, 0.3 * std::sin(2 * kPi * 1.6 * u)));
      break;
    case Gesture::kPoint:
      set(0, b.At(-0.22, 0.97 * H, 0.55), PointingHand(), Eigen::Vector3d(-0.8, 0, 0));
      break;
    case Gesture::kCountFingers:
      set(1, b.At(0.06, 0.8 * H, 0.33), CountingHand(static_cast<int>(u / 0.7) % 6), Eigen::Vector3d(1.2, 0, 0));
      break;
    case Gesture::kGrasp: {
      const FingerFlexion hand = Blend(OpenHand(), Fist(), 0.5 - 0.5 * std::cos(2 * kPi * 0.8 * u));
      set(0, b.At(-0.2, 0.7 * H, 0.35), hand, Eigen::Vector3d(-0.6, 0, 0));
      set(1, b.At(0.2, 0.7 * H, 0.35), hand, Eigen::Vector3d(0.6, 0, 0));
      break;
    }
    case Gesture::kClap: {
      const double gap = 0.035 + 0.13 * (0.5 - 0.5 * std::cos(2 * kPi * 1.4 * u));
      set(0, b.At(-gap, 0.78 * H, 0.36), OpenHand(), Eigen::Vector3d(-1.3, 0, 0));
      set(1, b.At(gap, 0.78 * H, 0.36), OpenHand(), Eigen::Vector3d(1.3, 0, 0));
      break;
    }
    case Gesture::kCrossArms:
      set(0, b.At(0.14, 0.74 * H, 0.24), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
      set(1, b.At(-0.14, 0.77 * H, 0.27), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
      break;
    case Gesture::kTouchFace: TouchFace(g, p, placed, set); break;
    case Gesture::kHug: Hug(g, p, placed, set); break;
    case Gesture::kHandshake: Handshake(g, p, u, placed, set); break;
  }
}

/// Reaches each arm that has a goal towards its target (blended from the rest wrist by the
/// goal's weight) and blends its hand and wrist pose in by the same weight.
void ReachGoals(const BodyModel& model, const ArmGoal (&goals)[2], BodyModelParams* q) {
  for (int side = 0; side < 2; ++side) {
    const ArmGoal& goal = goals[side];
    if (goal.weight <= 0) continue;
    const bool is_left = side == 1;
    const int wrist = is_left ? smplx::kLeftWrist : smplx::kRightWrist;
    const int first = is_left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
    const Eigen::Vector3d rest_wrist = model.Pose(*q, false).joints.col(wrist);
    ReachWithArm(model, is_left, rest_wrist + goal.weight * (goal.target - rest_wrist), q);
    const Eigen::VectorXd relaxed = q->Joints(first, 15);
    q->SetJoints(first, (1 - goal.weight) * relaxed + goal.weight * goal.hand);
    q->pose.col(wrist) = goal.weight * goal.wrist;
  }
}

/// Person p's gestures at time t, after every body is placed (a handshake reaches between
/// two people); a later gesture overrides an earlier one on the same arm.
void PerformGestures(const BodyModel& model, const ActorScript& a, int p, double t, const Placement& placed,
                     BodyModelParams* q) {
  ArmGoal goals[2];  // 0 = right, 1 = left
  for (const GestureSpan& g : a.gestures) {
    const double w = GestureWeight(g, t);
    if (w <= 0) continue;
    SetGestureGoals(g, p, t - g.start, placed, GoalSetter{goals, w});
  }
  ReachGoals(model, goals, q);
}

}  // namespace

TotalMotion::TotalMotion(const BodyModel& model, const TotalScenario& scenario, int frame_count, double fps)
    : frame_count_(frame_count), fps_(fps) {
  Require(frame_count >= 1, "frame_count must be >= 1");
  Require(fps > 0, "fps must be > 0");
  const int n = static_cast<int>(scenario.actors.size());
  const std::vector<std::vector<BodyState>> states = IntegrateWalks(scenario, frame_count, fps);
  params_.assign(n, std::vector<BodyModelParams>(frame_count));
  ModelPointEvaluator feet_eval(model, model.keypoints().body25);
  for (int f = 0; f < frame_count; ++f) {
    const double t = f / fps;
    Placement placed{std::vector<BodyFrame>(n), std::vector<double>(n)};
    for (int p = 0; p < n; ++p) {
      placed.frames[p] = PlaceBody(model, scenario.actors[p], states[p][f], t, feet_eval, &params_[p][f],
                                   &placed.shoulder_height[p]);
    }
    for (int p = 0; p < n; ++p) PerformGestures(model, scenario.actors[p], p, t, placed, &params_[p][f]);
  }
}

const BodyModelParams& TotalMotion::Params(int person, int frame) const {
  if (person < 0 || person >= person_count() || frame < 0 || frame >= frame_count_) {
    throw std::out_of_range("TotalMotion::Params: person " + std::to_string(person) + ", frame " + std::to_string(frame));
  }
  return params_[person][frame];
}

}  // namespace tcap
