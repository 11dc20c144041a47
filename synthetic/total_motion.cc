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
  return {"gestures", "interaction", "crowd", "handshake", "clap", "cross", "small", "hug"};
}

std::vector<std::string> HandScenarioNames() { return {"handshake", "clap", "cross", "small"}; }

TotalScenario MakeTotalScenario(const std::string& name, uint64_t seed) {
  SyntheticRng rng(MixSeed(seed, 0x70741));
  TotalScenario s;
  s.name = name;
  const auto actor = [&](double x, double y, int partner) {
    ActorScript a;
    for (int i = 0; i < 10; ++i) a.betas(i) = rng.Uniform(-1.5, 1.5);
    a.path = {{0.0, Eigen::Vector2d(x, y)}};
    a.face_partner = partner;
    a.talking = true;
    a.phase = rng.Uniform(0, 2 * kPi);
    return a;
  };
  using G = Gesture;
  if (name == "gestures") {
    s.camera_count = 6;
    s.actors = {actor(-0.75, 0.0, -1), actor(0.75, 0.3, -1)};
    s.actors[0].gestures = {{0.3, 2.3, G::kWave}, {2.6, 4.4, G::kPoint}, {4.8, 8.6, G::kCountFingers}, {8.9, 10.5, G::kGrasp}};
    s.actors[1].gestures = {{0.3, 2.9, G::kGrasp}, {3.2, 6.9, G::kCountFingers}, {7.2, 9.0, G::kWave}, {9.2, 10.5, G::kPoint}};
    // Person 1 steps aside and back while counting.
    s.actors[1].path = {{0.0, Eigen::Vector2d(0.75, 0.3)}, {4.0, Eigen::Vector2d(0.75, 0.3)},
                        {5.0, Eigen::Vector2d(0.55, -0.35)}, {7.5, Eigen::Vector2d(0.55, -0.35)},
                        {8.5, Eigen::Vector2d(0.75, 0.3)}};
    s.actors[1].path_period = 12.0;
  } else if (name == "interaction") {
    s.camera_count = 8;
    s.actors = {actor(-0.42, 0.8, 1), actor(0.42, 0.8, 0), actor(-0.6, -0.85, -1), actor(0.6, -0.85, -1)};
    s.actors[0].gestures = {{0.4, 3.6, G::kHandshake, 1}, {4.0, 5.6, G::kWave}, {6.0, 9.0, G::kHandshake, 1}};
    s.actors[1].gestures = {{0.4, 3.6, G::kHandshake, 0}, {4.0, 5.8, G::kCountFingers}, {6.0, 9.0, G::kHandshake, 0}};
    s.actors[2].gestures = {{0.3, 3.5, G::kClap}, {3.9, 6.0, G::kGrasp}, {6.4, 9.5, G::kClap}};
    s.actors[3].gestures = {{0.3, 2.5, G::kGrasp}, {2.8, 6.2, G::kClap}, {6.6, 8.4, G::kPoint}};
  } else if (name == "crowd") {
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
  } else if (name == "handshake") {
    s.camera_count = 6;
    s.actors = {actor(-0.42, 0.2, 1), actor(0.42, 0.2, 0)};
    s.actors[0].gestures = {{0.2, 4.6, G::kHandshake, 1}, {5.0, 6.4, G::kWave}, {6.8, 11.0, G::kHandshake, 1}};
    s.actors[1].gestures = {{0.2, 4.6, G::kHandshake, 0}, {5.0, 6.4, G::kGrasp}, {6.8, 11.0, G::kHandshake, 0}};
  } else if (name == "clap") {
    s.camera_count = 6;
    s.actors = {actor(-0.375, 0.0, -1), actor(0.375, 0.0, -1)};
    s.actors[0].gestures = {{0.2, 4.0, G::kClap}, {4.3, 6.5, G::kGrasp}, {6.8, 11.0, G::kClap}};
    s.actors[1].gestures = {{0.2, 2.6, G::kGrasp}, {2.9, 7.5, G::kClap}, {7.8, 11.0, G::kGrasp}};
  } else if (name == "cross") {
    s.camera_count = 6;
    s.actors = {actor(-0.4, 0.1, 1), actor(0.4, 0.1, 0)};
    s.actors[0].gestures = {{0.2, 3.0, G::kCrossArms}, {3.3, 6.0, G::kTouchFace, 1}, {6.3, 11.0, G::kCrossArms}};
    s.actors[1].gestures = {{0.2, 2.4, G::kTouchFace, 0}, {2.7, 6.5, G::kCrossArms}, {6.8, 11.0, G::kTouchFace, 0}};
  } else if (name == "hug") {
    s.camera_count = 6;
    s.actors = {actor(-0.2, 0.1, 1), actor(0.2, 0.1, 0)};
    s.actors[0].gestures = {{0.2, 3.8, G::kHug, 1}, {4.2, 5.4, G::kHandshake, 1}, {5.8, 11.0, G::kHug, 1}};
    s.actors[1].gestures = {{0.2, 3.8, G::kHug, 0}, {4.2, 5.4, G::kHandshake, 0}, {5.8, 11.0, G::kHug, 0}};
  } else if (name == "small") {
    s = MakeTotalScenario("gestures", seed);
    s.name = name;
    s.rig_radius = 8.0;
    s.focal_px = 700.0;
  } else {
    std::string known;
    for (const std::string& n : TotalScenarioNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown total-capture scenario '" + name + "' (known: " + known + ")");
  }
  return s;
}

TotalMotion::TotalMotion(const BodyModel& model, const TotalScenario& scenario, int frame_count, double fps)
    : frame_count_(frame_count), fps_(fps) {
  Require(frame_count >= 1, "frame_count must be >= 1");
  Require(fps > 0, "fps must be > 0");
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

  params_.assign(n, std::vector<BodyModelParams>(frame_count));
  ModelPointEvaluator feet_eval(model, model.keypoints().body25);
  for (int f = 0; f < frame_count; ++f) {
    const double t = f / fps;
    std::vector<BodyFrame> frames(n);
    std::vector<double> shoulder_height(n);
    for (int p = 0; p < n; ++p) {
      const ActorScript& a = scenario.actors[p];
      const BodyState& s = states[p][f];
      BodyModelParams& q = params_[p][f];
      q.betas = a.betas;
      const Eigen::Matrix3Xd rest = model.RestJoints(q);
      shoulder_height[p] = rest(1, smplx::kLeftShoulder) - std::min(rest(1, smplx::kLeftAnkle), rest(1, smplx::kRightAnkle)) + 0.07;
      const Eigen::Vector3d forward(std::cos(s.heading), std::sin(s.heading), 0), up = Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d left = up.cross(forward);
      Eigen::Matrix3d world_from_model;
      world_from_model << left, up, forward;
      q.pose.col(0) = MatrixToAxisAngle(world_from_model);
      // Legs: the gait (right leg at phase phi, left at phi + pi); a gentle sway when standing.
      const double A = s.gait_amplitude, phi = s.gait_phase;
      const double sway = 0.03 * std::sin(0.9 * t + a.phase);
      for (int side = 0; side < 2; ++side) {
        const double ph = phi + side * kPi;  // side 0 = right
        const int hip = side == 0 ? smplx::kRightHip : smplx::kLeftHip;
        const int knee = side == 0 ? smplx::kRightKnee : smplx::kLeftKnee;
        const int ankle = side == 0 ? smplx::kRightAnkle : smplx::kLeftAnkle;
        q.pose.col(hip) = Eigen::Vector3d(-0.4 * A * std::sin(ph) + sway, 0, 0);
        q.pose.col(knee) = Eigen::Vector3d(0.05 + 0.6 * A * std::max(0.0, std::sin(ph + 0.6)), 0, 0);
        q.pose.col(ankle) = Eigen::Vector3d(0.12 * A * std::sin(ph) - sway, 0, 0);
      }
      q.pose.col(smplx::kSpine1) = Eigen::Vector3d(-0.6 * sway, 0, 0);
      q.pose.col(smplx::kNeck) = Eigen::Vector3d(0.05 * std::sin(0.7 * t + a.phase), 0.5 * s.head_yaw, 0);
      q.pose.col(smplx::kHead) = Eigen::Vector3d(0.08 * std::sin(0.5 * t + 2 * a.phase), 0.5 * s.head_yaw, 0);
      // Relaxed arms, swinging against the legs.
      for (int side = 0; side < 2; ++side) {
        const bool is_left = side == 1;
        const double sign = is_left ? -1.0 : 1.0;  // arm down: about z by -1.25 (left), +1.25 (right)
        const double swing = -0.3 * A * std::sin(phi + (is_left ? 0.0 : kPi));
        q.pose.col(is_left ? smplx::kLeftShoulder : smplx::kRightShoulder) =
            MatrixToAxisAngle(Rx(swing) * Rz(sign * 1.25));
        q.pose.col(is_left ? smplx::kLeftElbow : smplx::kRightElbow) = Eigen::Vector3d(0, sign * 0.25, 0);
        q.SetJoints(is_left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, HandPose(RelaxedHand(), is_left));
      }
      // Talking: the jaw opens at syllable rate; expressions drift.
      if (a.talking) {
        const double syllable = 0.5 + 0.5 * std::sin(2 * kPi * 3.2 * t + a.phase);
        const double phrase = Smooth(0.5 + std::sin(2 * kPi * 0.25 * t + a.phase));
        q.pose.col(smplx::kJaw) = Eigen::Vector3d(0.03 + 0.2 * syllable * phrase, 0, 0);
        for (int e = 0; e < 10; ++e) q.expression(e) = 0.8 * std::sin(2 * kPi * (0.13 + 0.05 * e) * t + a.phase + e);
      }
      // Stand on the floor: translate so the lowest foot keypoint touches it.
      q.transl = Eigen::Vector3d(s.position.x(), s.position.y(), 0) - rest.col(smplx::kPelvis) +
                 Eigen::Vector3d(0, 0, rest(1, smplx::kPelvis));
      Eigen::Matrix3Xd keypoints;
      const auto x = q.ToVector();
      feet_eval.Evaluate(x.data(), &keypoints, nullptr);
      double lowest = keypoints(2, kFootKeypoints[0]);
      for (int k : kFootKeypoints) lowest = std::min(lowest, keypoints(2, k));
      q.transl.z() -= lowest - 0.01;
      frames[p] = {Eigen::Vector3d(s.position.x(), s.position.y(), 0), left, up, forward};
    }
    // Gestures, after every body is placed (a handshake reaches between two people).
    for (int p = 0; p < n; ++p) {
      BodyModelParams& q = params_[p][f];
      const BodyFrame& b = frames[p];
      const double H = shoulder_height[p];
      ArmGoal goals[2];  // 0 = right, 1 = left
      for (const GestureSpan& g : scenario.actors[p].gestures) {
        const double w = GestureWeight(g, t);
        if (w <= 0) continue;
        const double u = t - g.start;
        const auto set = [&](int side, const Eigen::Vector3d& target, const FingerFlexion& hand, const Eigen::Vector3d& wrist) {
          goals[side] = {target, HandPose(hand, side == 1), wrist, w};
        };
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
          case Gesture::kTouchFace: {
            Require(g.partner >= 0 && g.partner < n && g.partner != p, "a face touch needs a partner");
            // Next to the partner's cheek, at head height, on this person's right.
            const Eigen::Vector3d partner_head = frames[g.partner].origin + Eigen::Vector3d(0, 0, 1.12 * shoulder_height[g.partner]);
            const Eigen::Vector3d target = partner_head - 0.16 * (partner_head - b.origin).normalized().cwiseProduct(Eigen::Vector3d(1, 1, 0)) -
                                           0.08 * b.left;
            set(0, target, OpenHand(), Eigen::Vector3d(-1.0, 0, 0));
            break;
          }
          case Gesture::kHug: {
            Require(g.partner >= 0 && g.partner < n && g.partner != p, "a hug needs a partner");
            // Hands on the partner's back, one high, one low; the partner faces this person.
            const BodyFrame& other = frames[g.partner];
            const double h = shoulder_height[g.partner];
            set(0, other.At(0.12, 0.85 * h, -0.14), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
            set(1, other.At(-0.1, 0.7 * h, -0.13), RelaxedHand(), Eigen::Vector3d(0, 0, 0));
            break;
          }
          case Gesture::kHandshake: {
            Require(g.partner >= 0 && g.partner < n && g.partner != p, "a handshake needs a partner");
            const Eigen::Vector3d middle = 0.5 * (b.origin + frames[g.partner].origin);
            const double height = 0.33 * (H + shoulder_height[g.partner]) + 0.03 * std::sin(2 * kPi * 2.0 * u);
            // Each right hand reaches just short of the middle, from its own side.
            const Eigen::Vector3d target = middle + Eigen::Vector3d(0, 0, height) - 0.035 * b.forward - 0.03 * b.left;
            set(0, target, Blend(OpenHand(), Fist(), 0.5), Eigen::Vector3d(-1.2, 0, 0));
            break;
          }
        }
      }
      for (int side = 0; side < 2; ++side) {
        const ArmGoal& goal = goals[side];
        if (goal.weight <= 0) continue;
        const bool is_left = side == 1;
        const int wrist = is_left ? smplx::kLeftWrist : smplx::kRightWrist;
        const int first = is_left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
        const Eigen::Vector3d rest_wrist = model.Pose(q, false).joints.col(wrist);
        ReachWithArm(model, is_left, rest_wrist + goal.weight * (goal.target - rest_wrist), &q);
        const Eigen::VectorXd relaxed = q.Joints(first, 15);
        q.SetJoints(first, (1 - goal.weight) * relaxed + goal.weight * goal.hand);
        q.pose.col(wrist) = goal.weight * goal.wrist;
      }
    }
  }
}

const BodyModelParams& TotalMotion::Params(int person, int frame) const {
  if (person < 0 || person >= person_count() || frame < 0 || frame >= frame_count_) {
    throw std::out_of_range("TotalMotion::Params: person " + std::to_string(person) + ", frame " + std::to_string(frame));
  }
  return params_[person][frame];
}

}  // namespace tcap
