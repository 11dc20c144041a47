#pragma once
/// @file Whole-body motion for the synthetic total-capture world: people of varied shapes
/// standing, turning and walking (the skeleton world's floor paths and gait), performing
/// hand gestures (wave, point, count fingers, grasp, clap, handshake) and talking (jaw and
/// expression), as SMPL-X-layout parameters of a body model, frame by frame.
///
/// World frame: metres, z up, floor z = 0. Each person's global orientation maps the
/// model's (left, up, forward) axes to the person's left, world z and heading direction;
/// gesture targets are placed in that frame, from the floor point under the pelvis.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "synthetic/motion.h"

namespace tcap {

/// What the hands do.
enum class Gesture {
  kWave, kPoint, kCountFingers, kGrasp, kClap, kHandshake,
  kCrossArms,  ///< both hands cross in front of the chest, each on the other side
  kTouchFace,  ///< the right hand reaches next to the partner's face
  kHug,        ///< both arms reach around the partner's back
};

/// "wave", "point", "count", "grasp", "clap", "handshake", "cross", "touch-face".
const char* GestureName(Gesture gesture);

/// One gesture performed from `start` to `end` (s), ramping in and out over 0.4 s.
struct GestureSpan {
  double start = 0.0, end = 0.0;
  Gesture gesture = Gesture::kWave;
  int partner = -1;  ///< the other person of a handshake or a face touch
};

/// One person's script.
struct ActorScript {
  Eigen::Matrix<double, 10, 1> betas = Eigen::Matrix<double, 10, 1>::Zero();
  std::vector<PathWaypoint> path;   ///< floor waypoints (see FloorPath); one = standing there
  double path_period = 1000.0;      ///< s
  int face_partner = -1;            ///< whom to face when standing (-1: the rig centre)
  std::vector<GestureSpan> gestures;
  bool talking = false;
  double phase = 0.0;               ///< varies sway, talking and head motion between people
};

/// A named scene: its people and the camera count it is meant for.
struct TotalScenario {
  std::string name;
  int camera_count = 6;
  std::vector<ActorScript> actors;
  /// Rig overrides (0 = the world options' own): a far, wide rig makes hands small.
  double rig_radius = 0.0;
  double focal_px = 0.0;
};

/// The built-in scenarios:
///  - "gestures": 2 people, 6 cameras; waving, pointing, counting fingers, grasping, talking.
///  - "interaction": 4 people, 8 cameras; one pair shakes hands twice, the other claps and
///    grasps; everybody talks.
///  - "crowd": 7 people, 8 cameras; a ring of six around one, gestures in turn, a handshake
///    and two people walking out and back.
/// and the hard cases of hand bootstrapping (tcap bench hands):
///  - "handshake": 2 people, 6 cameras, shaking right hands almost all the time;
///  - "clap": 2 people side by side 0.75 m apart, clapping and grasping: two people's hands
///    close together, and in side views one person's two hands overlap;
///  - "cross": 2 people face to face, crossing their arms in front of the chest and
///    reaching next to each other's face;
///  - "small": the "gestures" people on an 8 m rig with a short lens: hands about 20 px tall;
/// and close interaction for the feedback ablation (tcap bench interaction):
///  - "hug": 2 people 0.4 m apart, face to face, hugging (arms around each other's back)
///    between handshakes, 6 cameras.
///  - "enter": 3 people, 5 cameras (Shelf's count); one walks in from outside the group and
///    stops 0.45 m beside another, reaches next to their face across their crossed arms,
///    then shakes hands; a third claps nearby.
/// Shapes are drawn from `seed` (betas in [-1.5, 1.5]).
/// @throws std::invalid_argument for an unknown name (the message lists the known ones).
TotalScenario MakeTotalScenario(const std::string& name, uint64_t seed);
/// The names MakeTotalScenario knows.
std::vector<std::string> TotalScenarioNames();
/// The hard scenarios of hand bootstrapping (a subset of TotalScenarioNames()).
std::vector<std::string> HandScenarioNames();

/// Precomputed parameters of every person and frame of a scenario.
class TotalMotion {
 public:
  /// @throws std::invalid_argument for frame_count < 1, fps <= 0 or an invalid script.
  TotalMotion(const BodyModel& model, const TotalScenario& scenario, int frame_count, double fps);

  int person_count() const { return static_cast<int>(params_.size()); }
  int frame_count() const { return frame_count_; }
  double fps() const { return fps_; }
  /// @throws std::out_of_range for a person or frame outside the motion.
  const BodyModelParams& Params(int person, int frame) const;

 private:
  std::vector<std::vector<BodyModelParams>> params_;  // [person][frame]
  int frame_count_;
  double fps_;
};

}  // namespace tcap
