#include "synthetic/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "synthetic/motion.h"
#include "synthetic/random.h"
#include "synthetic/rig.h"

namespace tcap {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kRShoulder = 2;  // Body25Layout() index

// The pair's script (s). The first half is mirrored in time, so the period is twice it.
constexpr double kCrossTime = 1.0;      // person 0 is at the crossing point
constexpr double kTurnTime = 2.0;       // person 0 reaches the end of its straight walk
constexpr double kMeetTime = 2.6;       // both stand face to face
constexpr double kHalfScript = 3.4;     // mirror point: the stand lasts 2 x 0.8 s
constexpr double kSpeed0 = 0.85;        // m/s along the chord
constexpr double kSpeed1 = 1.4;         // m/s across it: fast, so the closest approach stays wide
constexpr double kMeetDistance = 0.55;  // m between the two pelvises while shaking hands

void Require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("SyntheticWorldOptions.") + field + ": " + what);
}

Eigen::Vector2d Xy(const Eigen::Vector3d& v) { return v.head<2>(); }

// Where and how persons 0 and 1 cross: a chord between the two most nearly opposite
// cameras, the crossing point X on it, its direction c and the normal n (pointing away
// from the rig centre, where the other people walk).
struct PairGeometry {
  Eigen::Vector2d X = Eigen::Vector2d::Zero(), c = Eigen::Vector2d::UnitX(), n = Eigen::Vector2d::UnitY();
  Eigen::Vector2d away = Eigen::Vector2d::UnitY();  // from the centre towards the pair's side
  double ahead = 0.3;  // m: person 1 crosses this far ahead of person 0
  std::pair<int, int> views{-1, -1};
};

PairGeometry CrossingGeometry(const std::vector<Camera>& cams, const SyntheticWorldOptions& o) {
  PairGeometry g;
  double depth = o.rig_radius;  // distance from the crossing to the nearer end camera
  if (cams.size() >= 2) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < cams.size(); ++i) {
      for (size_t j = i + 1; j < cams.size(); ++j) {
        const Eigen::Vector2d a = Xy(cams[i].center()), d = (Xy(cams[j].center()) - a).normalized();
        const Eigen::Vector2d foot = a - a.dot(d) * d;  // chord point nearest the centre
        if (foot.norm() < best - 1e-9) {
          best = foot.norm();
          g.views = {static_cast<int>(i), static_cast<int>(j)};
          g.c = d;
          g.X = foot;
        }
      }
    }
  } else {
    g.c = Xy(cams[0].center()).normalized();  // a lone camera looks along the crossing
  }
  if (g.X.norm() < 0.3) {
    g.X += 0.9 * g.c;  // even rigs: the chord passes the centre; keep X on it, off-centre
    g.away = g.c;
  } else {
    g.away = g.X.normalized();
  }
  g.n = Eigen::Vector2d(-g.c.y(), g.c.x());
  if (g.n.dot(g.away) < 0) g.n = -g.n;
  if (g.views.first >= 0) {
    depth = std::min((Xy(cams[g.views.first].center()) - g.X).norm(), (Xy(cams[g.views.second].center()) - g.X).norm());
  }
  // Two pelvises on one viewing line at depths D and D + ahead differ in the image by
  // about f * h * ahead / D^2 vertically (h: camera height above the pelvis). Aim for
  // 30 px, within what keeps the pair from colliding.
  const double h = std::max(0.3, o.camera_height - BodyProportions::kHipHeight * 1.75);
  g.ahead = std::clamp(30.0 * depth * depth / (o.focal_px * h), 0.3, 0.5);
  return g;
}

// Appends the time mirror of a half script (t -> 2T - t), dropping the point that would
// fall on the period itself (the path wraps back to the first waypoint there).
std::vector<PathWaypoint> Mirrored(std::vector<PathWaypoint> half, double T) {
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i) {
    const double t = 2.0 * T - half[i].time;
    if (t < 2.0 * T - 1e-9) half.push_back({t, half[i].position});
  }
  return half;
}

// Reach weight of a scheduled handshake: smooth rise, hold, smooth fall (seconds).
double ReachWeight(double t, double start, double rise, double hold, double fall) {
  auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  if (t < start + rise) return smooth((t - start) / rise);
  return 1.0 - smooth((t - start - rise - hold) / fall);
}

// Ground truth: ids are person indices, every joint estimated (confidence 1).
std::vector<Skeleton3D> ToSkeletons(const std::vector<Eigen::Matrix3Xd>& poses) {
  std::vector<Skeleton3D> truth(poses.size());
  for (size_t p = 0; p < poses.size(); ++p) {
    truth[p].id = static_cast<int>(p);
    truth[p].joints.resize(4, poses[p].cols());
    truth[p].joints.topRows<3>() = poses[p];
    truth[p].joints.row(3).setOnes();
  }
  return truth;
}

/// The circular rig the options describe.
CircularRigOptions RigOptions(const SyntheticWorldOptions& o) {
  CircularRigOptions rig;
  rig.camera_count = o.camera_count;
  rig.radius = o.rig_radius;
  rig.height = o.camera_height;
  rig.look_at = Eigen::Vector3d(0, 0, o.look_at_height);
  rig.image_width = o.image_width;
  rig.image_height = o.image_height;
  rig.focal_px = o.focal_px;
  rig.k1 = o.lens_k1;
  return rig;
}

/// K people with ids and statures drawn from `rng`.
std::vector<SyntheticPerson> DrawPeople(int K, SyntheticRng& rng) {
  std::vector<SyntheticPerson> people(K);
  for (int p = 0; p < K; ++p) {
    people[p].id = p;
    people[p].stature = rng.Uniform(1.6, 1.9);
  }
  // Similar statures keep the crossing pair superimposed at pelvis height in both views.
  if (K >= 2) people[1].stature = std::clamp(people[0].stature + rng.Uniform(-0.02, 0.02), 1.6, 1.9);
  return people;
}

/// The floor paths of persons 0 and 1 (only 0 when K < 2), each of period 2 kHalfScript.
std::vector<FloorPath> PairPaths(const PairGeometry& g, bool crossing, int K) {
  std::vector<FloorPath> paths;
  // Person 0 walks the chord through X; person 1 crosses it `ahead` further on, at the
  // same moment, so both stand on the chord then. Afterwards they meet face to face.
  const Eigen::Vector2d end0 = g.X + kSpeed0 * (kTurnTime - kCrossTime) * g.c;
  const Eigen::Vector2d cross1 = g.X + g.ahead * g.c;
  const double t1_start = kCrossTime - 0.9 / kSpeed1, t1_end = kCrossTime + 1.0 / kSpeed1;
  const Eigen::Vector2d end1 = cross1 - 1.0 * g.n;
  const Eigen::Vector2d meet = 0.5 * (end0 + end1), u = (end0 - end1).normalized();
  const Eigen::Vector2d stand0 = meet + 0.5 * kMeetDistance * u, stand1 = meet - 0.5 * kMeetDistance * u;
  paths.emplace_back(Mirrored({{0.0, g.X - kSpeed0 * kCrossTime * g.c},
                               {kTurnTime, end0},
                               {kMeetTime, stand0},
                               {kHalfScript, stand0}},
                              kHalfScript),
                     2.0 * kHalfScript);
  if (K >= 2) {
    // Without crossing, person 1 walks parallel to person 0, 1 m to the inside.
    const Eigen::Vector2d start1 = crossing ? Eigen::Vector2d(cross1 + 0.9 * g.n)
                                            : Eigen::Vector2d(g.X - kSpeed0 * kCrossTime * g.c - 1.0 * g.n);
    paths.emplace_back(Mirrored({{t1_start, start1}, {t1_end, end1}, {kMeetTime, stand1}, {kHalfScript, stand1}},
                                kHalfScript),
                       2.0 * kHalfScript);
  }
  return paths;
}

/// Appends the circles of everybody after the pair (K - 2 people) to `paths`.
void AddRingPaths(const PairGeometry& g, int K, SyntheticRng& rng, std::vector<FloorPath>* paths) {
  // Everybody else circles on the far side of the centre: rings of 0.45 m and 0.9 m radius,
  // walked in opposite directions at one speed per ring so people on a ring keep their
  // spacing. Walkers beyond the first eight (crowds of more than 10) take an outer ring of
  // 1.35 m, so the worlds of up to 10 people do not depend on the crowd limit.
  const Eigen::Vector2d ring_centre = -1.35 * g.away;
  const double ring_speed[2] = {rng.Uniform(0.9, 1.2), rng.Uniform(0.9, 1.2)};
  const int walkers = std::max(0, K - 2), inner = std::min(walkers, 8);
  for (int k = 0; k < walkers; ++k) {
    const bool outer = k >= 8;
    const int ring = outer ? 0 : k % 2, slot = outer ? k - 8 : k / 2;
    const int on_ring = outer ? walkers - 8 : (inner - ring + 1) / 2;
    const double radius = outer ? 1.35 : ring == 0 ? 0.45 : 0.9, direction = ring == 0 ? 1.0 : -1.0;
    const double period = 2.0 * kPi * radius / ring_speed[ring];
    const double phase0 = 2.0 * kPi * slot / on_ring + 0.5 * ring + rng.Uniform(-0.25, 0.25);
    constexpr int kSides = 24;
    std::vector<PathWaypoint> circle;
    for (int i = 0; i < kSides; ++i) {
      const double a = phase0 + direction * 2.0 * kPi * i / kSides;
      circle.push_back({period * i / kSides, ring_centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a))});
    }
    paths->emplace_back(std::move(circle), period);
  }
}

/// A walk of the crossing pair with its gait shifted so that the person is in mid-stance
/// (phase 0.5 mod pi: pelvis near its highest) at the crossing, whatever its speed: both
/// pelvises then stand at nearly the same height and the superposition in the end views holds.
std::vector<BodyState> WalkInStepAtCrossing(const FloorPath& path, const WalkStyle& style, const FloorPath* partner,
                                            const SyntheticWorldOptions& o) {
  const int crossing_frame = static_cast<int>(std::lround(kCrossTime * o.fps));
  std::vector<BodyState> states = IntegrateWalk(path, style, std::max(o.frame_count, crossing_frame + 1), o.fps, partner);
  const double phase = states[crossing_frame].gait_phase;
  const double shift = 0.5 - phase + kPi * std::round((phase - 0.5) / kPi);
  for (BodyState& s : states) s.gait_phase += shift;
  states.resize(o.frame_count);
  return states;
}

/// Every person's walk along its path, gait and head phases drawn from `rng`; the pair
/// faces each other when standing.
std::vector<std::vector<BodyState>> IntegrateWalks(const std::vector<FloorPath>& paths,
                                                   const std::vector<SyntheticPerson>& people,
                                                   const SyntheticWorldOptions& o, SyntheticRng& rng) {
  const int K = static_cast<int>(people.size());
  std::vector<std::vector<BodyState>> states(K);
  for (int p = 0; p < K; ++p) {
    WalkStyle style;
    style.stature = people[p].stature;
    style.initial_gait_phase = rng.Uniform(0.0, 2.0 * kPi);
    style.head_phase = rng.Uniform(0.0, 2.0 * kPi);
    const FloorPath* partner = p < 2 && K >= 2 ? &paths[1 - p] : nullptr;
    if (p < 2 && K >= 2 && o.crossing) {
      states[p] = WalkInStepAtCrossing(paths[p], style, partner, o);
    } else {
      states[p] = IntegrateWalk(paths[p], style, o.frame_count, o.fps, partner);
    }
  }
  return states;
}

}  // namespace

void SyntheticWorldOptions::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  Require(person_count >= 1 && person_count <= 16, "person_count", "must lie in [1, 16]");
  Require(camera_count >= 1 && camera_count <= 64, "camera_count", "must lie in [1, 64]");
  Require(frame_count >= 1, "frame_count", "must be >= 1");
  Require(finite(fps) && fps > 0, "fps", "must be positive");
  Require(finite(rig_radius) && rig_radius >= 3.0, "rig_radius",
          "must be >= 3 m (people walk up to about 2.3 m from the centre)");
  Require(finite(camera_height) && camera_height > 0, "camera_height", "must be positive");
  Require(finite(look_at_height), "look_at_height", "must be finite");
  Require(image_width > 0, "image_width", "must be positive");
  Require(image_height > 0, "image_height", "must be positive");
  Require(finite(focal_px) && focal_px > 0, "focal_px", "must be positive");
  Require(finite(lens_k1) && std::abs(lens_k1) <= 0.5, "lens_k1", "must lie in [-0.5, 0.5]");
  try {
    ErrorModel().Validate();
  } catch (const std::invalid_argument& e) {
    // The detector names its own field; the options use the same field names.
    const std::string what = e.what();
    throw std::invalid_argument("SyntheticWorldOptions." + what.substr(what.find('.') + 1));
  }
}

DetectorErrorModel SyntheticWorldOptions::ErrorModel() const {
  DetectorErrorModel m;
  m.pixel_noise_sigma = pixel_noise_sigma;
  m.miss_rate = miss_rate;
  m.false_positive_rate = false_positive_rate;
  m.paf_confusion_distance_px = paf_confusion_distance_px;
  m.occlusion_radius_px = occlusion_radius_px;
  m.occlusion_miss_rate = occlusion_miss_rate;
  m.left_right_flip_rate = left_right_flip_rate;
  return m;
}

SyntheticWorld::SyntheticWorld(const SyntheticWorldOptions& options) : options_(options) {
  options_.Validate();
  const SyntheticWorldOptions& o = options_;
  cameras_ = MakeCircularRig(RigOptions(o));
  SyntheticRng rng(MixSeed(o.seed, 0x5ce7e));
  const PairGeometry g = CrossingGeometry(cameras_, o);
  crossing_views_ = g.views;
  const int K = o.person_count;
  people_ = DrawPeople(K, rng);
  std::vector<FloorPath> paths = PairPaths(g, o.crossing, K);
  pair_period_ = 2.0 * kHalfScript;
  AddRingPaths(g, K, rng, &paths);
  states_ = IntegrateWalks(paths, people_, o, rng);
  reach_start_.assign(K, -1.0);
  if (K >= 2 && o.interaction) {
    reach_start_[0] = 2.75;  // person 0 offers its hand, person 1 answers a moment later
    reach_start_[1] = 2.85;
  }
}

const SkeletonLayout& SyntheticWorld::layout() const { return Body25Layout(); }

std::vector<Eigen::Matrix3Xd> SyntheticWorld::Pose(int t) const {
  if (t < 0 || t >= options_.frame_count)
    throw std::out_of_range("SyntheticWorld: frame " + std::to_string(t) + " out of range");
  const int K = options_.person_count;
  std::vector<Eigen::Matrix3Xd> poses(K);
  for (int p = 0; p < K; ++p) poses[p] = PoseBody25(people_[p].stature, states_[p][t]);
  if (K >= 2 && reach_start_[0] >= 0) {
    const double tau = std::fmod(t / options_.fps, pair_period_);
    const double w0 = ReachWeight(tau, reach_start_[0], 0.35, 0.75, 0.3);
    const double w1 = ReachWeight(tau, reach_start_[1], 0.35, 0.6, 0.3);
    if (w0 > 0 || w1 > 0) {
      // Hands meet midway between the two right shoulders at 0.6 of the mean stature,
      // the wrists 7 cm apart along the line between the two people.
      Eigen::Vector3d meet = 0.5 * (poses[0].col(kRShoulder) + poses[1].col(kRShoulder));
      meet.z() = 0.3 * (people_[0].stature + people_[1].stature);
      const Eigen::Vector2d d = states_[1][t].position - states_[0][t].position;
      const Eigen::Vector3d u =
          d.norm() > 1e-6 ? Eigen::Vector3d(d.x(), d.y(), 0).normalized() : Eigen::Vector3d::UnitX();
      const ReachTarget r0{meet - 0.035 * u, w0}, r1{meet + 0.035 * u, w1};
      poses[0] = PoseBody25(people_[0].stature, states_[0][t], &r0);
      poses[1] = PoseBody25(people_[1].stature, states_[1][t], &r1);
    }
  }
  return poses;
}

std::vector<Skeleton3D> SyntheticWorld::Truth(int t) const { return ToSkeletons(Pose(t)); }

SyntheticFrame SyntheticWorld::Frame(int t) const {
  const std::vector<Eigen::Matrix3Xd> poses = Pose(t);
  SyntheticFrame frame;
  frame.index = t;
  frame.time = t / options_.fps;
  LabelledDetections labelled =
      SimulateDetections(cameras_, layout(), poses, options_.ErrorModel(), MixSeed(options_.seed, 0xde7ec7ULL + t));
  frame.detections = std::move(labelled.detections);
  frame.candidate_person = std::move(labelled.owner);  // person index == person id
  frame.truth = ToSkeletons(poses);
  return frame;
}

ViewDetections SyntheticWorld::CameraDetections(int t, int camera) const {
  return SimulateViewDetections(cameras_, camera, layout(), Pose(t), options_.ErrorModel(),
                                MixSeed(options_.seed, 0xde7ec7ULL + t));
}

std::vector<SyntheticFrame> SyntheticWorld::Generate() const {
  std::vector<SyntheticFrame> frames;
  frames.reserve(options_.frame_count);
  for (int t = 0; t < options_.frame_count; ++t) frames.push_back(Frame(t));
  return frames;
}

}  // namespace tcap
