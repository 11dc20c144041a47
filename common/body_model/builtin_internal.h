#pragma once
/// @file Internals of the built-in body model (builtin_model.h), shared by the
/// builtin_*.cc files and nothing else: the design constants, the shape "knobs" the betas
/// drive, and the builders of the skeleton, the mesh and the marker vertices.
///
/// The builders are plain geometry: given knob values they place every joint, mesh vertex
/// and marker at a 1.75 m stature; builtin_model.cc then scales for beta0 and turns the
/// builders into a linear model by central differences in each beta (see there).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/body_model/anthropometry.h"
#include "common/body_model/body_model.h"
#include "common/body_model/smplx_layout.h"

namespace tcap::builtin_detail {

/// Every tunable constant of the built-in model, in one place.
struct Design {
  static constexpr double kStature = 1.75;  ///< m, the mean stature (betas = 0)

  // Shape space: the effect of one unit of each beta (see builtin_model.h).
  static constexpr double kStaturePerBeta = 0.04;     ///< beta0: m of stature
  static constexpr double kLegPerBeta = 0.015;        ///< beta1: m of leg length, taken from the trunk
  static constexpr double kShoulderPerBeta = 0.010;   ///< beta2: m per side of biacromial half-breadth
  static constexpr double kHipPerBeta = 0.008;        ///< beta3: m per side of hip half-breadth
  static constexpr double kArmScalePerBeta = 0.03;    ///< beta4: relative arm length
  static constexpr double kGirthScalePerBeta = 0.08;  ///< beta5: relative trunk, neck and limb radii
  static constexpr double kHeadScalePerBeta = 0.04;   ///< beta6: relative head size
  static constexpr double kHandScalePerBeta = 0.05;   ///< beta7: relative hand size
  static constexpr double kNeckPerBeta = 0.010;       ///< beta8: m of neck length
  static constexpr double kFootScalePerBeta = 0.05;   ///< beta9: relative foot length

  // Skeleton placement not given by the anthropometric tables.
  static constexpr std::array<double, 3> kSpineFractions = {0.20, 0.42, 0.63};  ///< spine1..3 along MidHip-neck
  static constexpr double kCollarFraction = 0.35;  ///< collar joint x as a fraction of the shoulder half-breadth

  // Mesh resolution (vertices per ring).
  static constexpr int kTorsoRing = 20;
  static constexpr int kNeckRing = 12;
  static constexpr int kLimbRing = 10;
  static constexpr int kPalmRing = 12;
  static constexpr int kFingerRing = 8;
  static constexpr int kFootRing = 12;
  static constexpr int kHeadLongitudes = 16;
  static constexpr int kHeadLatitudes = 11;

  // Skinning: weight of bone j ~ 1 / distance^kSkinPower over the part's candidate bones,
  // influences below kSkinMinWeight dropped, at most kSkinMaxInfluences kept.
  static constexpr double kSkinPower = 4.0;
  static constexpr double kSkinMinWeight = 0.03;
  static constexpr int kSkinMaxInfluences = 4;

  /// Relaxed hand mean: flexion (rad) of the three segments of each finger, and the thumb's.
  static constexpr std::array<double, 3> kRelaxedFingerFlexion = {0.15, 0.30, 0.20};
  static constexpr std::array<double, 3> kRelaxedThumbFlexion = {0.05, 0.10, 0.15};
};

/// The schematic hand, in fractions of the hand length, in hand coordinates: "along" the
/// fingers (toward +x for the left hand, -x for the right), "up" (+y, the back of the hand
/// in the palm-down T-pose) and "across" (+z, toward the thumb). Metacarpal positions and
/// phalanx lengths follow adult bone lengths (Buryanov & Kotiuk 2010, rounded) plus the
/// fingertip pads, scaled so the middle fingertip lies at HandProportions::kMiddleFinger
/// beyond its knuckle; the thumb starts at the palm base (the CMC joint, SMPL-X's thumb1)
/// and points obliquely forward and down.
struct HandDesign {
  /// Proximal joint (MCP; CMC for the thumb), OpenPose finger order.
  static constexpr std::array<std::array<double, 3>, 5> kBase = {{
      {0.132, -0.063, 0.106}, {0.439, 0.0, 0.138}, {0.476, 0.0, 0.042}, {0.444, 0.0, -0.053}, {0.397, 0.0, -0.143}}};
  /// Segment lengths: proximal, middle, distal (to the fingertip).
  static constexpr std::array<std::array<double, 3>, 5> kLengths = {{
      {0.238, 0.169, 0.148}, {0.212, 0.127, 0.116}, {0.243, 0.148, 0.122}, {0.222, 0.143, 0.122},
      {0.175, 0.101, 0.106}}};
  /// Direction of each finger (along, up, across), normalized in use.
  static constexpr std::array<std::array<double, 3>, 5> kDirection = {{
      {0.906, -0.20, 0.423}, {1.0, 0.0, 0.05}, {1.0, 0.0, 0.0}, {1.0, 0.0, -0.04}, {1.0, 0.0, -0.09}}};
  /// Finger radius at the proximal joint.
  static constexpr std::array<double, 5> kRadius = {0.060, 0.046, 0.047, 0.044, 0.039};
};

/// The geometric quantities the betas drive; KnobsFromBetas() maps betas to these linearly.
struct ShapeKnobs {
  double stature_scale = 1.0;  ///< uniform scale about the floor point (0, 0, 0)
  double leg = 0.0;            ///< m added to the leg (hip height) and taken from the trunk
  double shoulder = 0.0;       ///< m added to each side of the shoulder half-breadth
  double hip = 0.0;            ///< m added to each side of the hip half-breadth
  double arm_scale = 1.0;      ///< scale of upper arm and forearm length
  double girth_scale = 1.0;    ///< scale of trunk, neck and limb radii
  double head_scale = 1.0;     ///< scale of the head about the head joint
  double hand_scale = 1.0;     ///< scale of the hands about the wrists
  double neck = 0.0;           ///< m added to the neck (neck to head joint)
  double foot_scale = 1.0;     ///< scale of the foot length about the ankle
};

/// Knob values for `betas` (linear; betas = 0 gives the defaults).
ShapeKnobs KnobsFromBetas(const Eigen::Matrix<double, smplx::kShapeCount, 1>& betas);

inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;
/// +1 for the left side (x > 0), -1 for the right.
inline double SideSign(int side) { return side == kLeft ? 1.0 : -1.0; }

/// Fingers in OpenPose order: 0 thumb, 1 index, 2 middle, 3 ring, 4 pinky.
inline constexpr int kFingerCount = 5;
/// SMPL-X joint of segment `segment` (0 = proximal .. 2 = distal) of `finger` on `side`.
int FingerJoint(int side, int finger, int segment);

/// Marker vertices, in order after the mesh vertices (index = marker begin + marker).
enum Marker : int {
  kMarkerEye = 0,         ///< + side: OpenPose eye (pupil on the corneal surface)
  kMarkerEar = 2,         ///< + side: OpenPose ear (tragion)
  kMarkerBigToe = 4,      ///< + side
  kMarkerSmallToe = 6,    ///< + side
  kMarkerHeel = 8,        ///< + side
  kMarkerFingertip = 10,  ///< + 5 side + finger (OpenPose finger order)
  kMarkerFace = 20,       ///< + iBUG index 0..67; the nose tip (30) is also BODY_25's nose
  kMarkerCount = 88,
};

/// The rest skeleton for some knob values, and the non-joint points the mesh and markers
/// are built around (m, model frame, 1.75 m stature before the stature scale).
struct Skeleton {
  Eigen::Matrix3Xd joints;                  ///< 3 x 55
  std::array<Eigen::Vector3d, smplx::kJointCount> bone_end;  ///< far end of each joint's bone
  Eigen::Vector3d head_origin;              ///< head frame origin (= head joint); axes = model axes
  double head_scale = 1.0;                  ///< head frame scale
  std::array<std::array<Eigen::Vector3d, kFingerCount>, 2> fingertips;
  std::array<double, 2> hand_length{};      ///< m
  std::array<Eigen::Vector3d, 2> heel, big_toe, small_toe;  ///< OpenPose foot keypoints
  std::array<Eigen::Vector3d, 2> toe_tip;                   ///< front end of the foot, at ball height
  std::array<double, 2> foot_length{};      ///< m
  double hip_height = 0.0, neck_height = 0.0, shoulder_half_breadth = 0.0;  ///< m
};

/// Places the rest joints and keypoint anchors (builtin_skeleton.cc).
Skeleton BuildSkeleton(const ShapeKnobs& knobs);

/// A head-frame point (relative to the head joint, at the nominal head size) in the model frame.
inline Eigen::Vector3d HeadPoint(const Skeleton& s, const Eigen::Vector3d& local) {
  return s.head_origin + s.head_scale * local;
}

/// The schematic head and face, in the head frame (m, nominal size), builtin_face.cc.
struct HeadDesign {
  /// Head-frame height of a floor height given as a fraction of stature.
  static double Level(double fraction_of_stature) {
    return (fraction_of_stature - HeadProportions::kHeadJointHeight) * Design::kStature;
  }
  static Eigen::Vector3d JawJoint() { return {0.0, 0.020, 0.012}; }  ///< in front of / below the tragion
  static Eigen::Vector3d EyeCentre(int side);  ///< eyeball centre (the eye joint)
  static Eigen::Vector3d Pupil(int side);      ///< on the cornea: OpenPose's eye keypoint
  static Eigen::Vector3d Ear(int side);        ///< tragion: OpenPose's ear keypoint
  static Eigen::Vector3d Top();                ///< vertex (top of the head)
};

/// The 68 iBUG 300-W landmarks at rest, head frame (builtin_face.cc).
std::array<Eigen::Vector3d, 68> FaceLandmarks();
/// Weight of the jaw joint (the rest follows the head) for landmark i.
double FaceJawWeight(int i);
/// Head-frame offset of landmark i per unit of expression coefficient c (see builtin_model.h).
Eigen::Vector3d FaceExpressionOffset(int c, int i);

/// A mesh under construction: triangles counter-clockwise seen from outside; each vertex
/// skinned either by explicit weights or by distance to the bones of a candidate group.
struct MeshBuild {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  std::vector<int> group;                              ///< per vertex; -1: explicit_skin
  std::vector<std::vector<SkinInfluence>> explicit_skin;  ///< per vertex (empty unless group -1)
  std::vector<std::vector<int>> groups;                ///< candidate joints of each group

  /// Adds a skin group of candidate joints; returns its index.
  int AddGroup(std::vector<int> joints) {
    groups.push_back(std::move(joints));
    return static_cast<int>(groups.size()) - 1;
  }
};

/// One cross-section of a tube: centre + ru cos(t) u + rv sin(t) v, made boxy by `exponent`
/// (2 = ellipse; larger = a rounded rectangle).
struct Ring {
  Eigen::Vector3d centre;
  Eigen::Vector3d u, v;  ///< unit, orthogonal
  double ru = 0.0, rv = 0.0;
  double exponent = 2.0;
};

/// A ring around `axis` (unit) with u the part of `reference` orthogonal to it.
Ring MakeRing(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, const Eigen::Vector3d& reference,
              double ru, double rv, double exponent = 2.0);

/// Appends a closed tube: the rings (each `segments` vertices) joined in order, closed by a
/// fan to `start_cap` before the first ring and to `end_cap` after the last. Faces are
/// oriented outward. Every vertex gets skin `group` (-1: explicit, to be set by the caller).
/// Returns the index of its first vertex.
int AddTube(const std::vector<Ring>& rings, int segments, const Eigen::Vector3d& start_cap,
            const Eigen::Vector3d& end_cap, int group, MeshBuild* mesh);

/// Appends the body mesh: trunk, neck, arms, legs, feet (builtin_mesh.cc).
void BuildBodyMesh(const Skeleton& s, const ShapeKnobs& knobs, MeshBuild* mesh);
/// Appends the hands: palms and fingers (builtin_hand.cc).
void BuildHandMesh(const Skeleton& s, MeshBuild* mesh);
/// Appends the head (cranium, lower face, nose; builtin_face.cc).
void BuildHeadMesh(const Skeleton& s, MeshBuild* mesh);

/// Computes skin weights for every group-skinned vertex from its distance to the bones of
/// its group (rest skeleton `s`), and copies explicit ones (builtin_mesh.cc).
std::vector<std::vector<SkinInfluence>> SkinMesh(const Skeleton& s, const MeshBuild& mesh);

/// Marker positions (kMarkerCount) for skeleton `s` (builtin_skeleton.cc).
std::vector<Eigen::Vector3d> MarkerPositions(const Skeleton& s);
/// Marker skin weights (builtin_skeleton.cc).
std::vector<std::vector<SkinInfluence>> MarkerSkin();

}  // namespace tcap::builtin_detail
