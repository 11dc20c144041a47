// The built-in model's rest skeleton and marker vertices, from the anthropometric
// proportions (anthropometry.h) and the shape knobs.

#include <Eigen/Geometry>

#include "common/body_model/builtin_internal.h"

namespace tcap::builtin_detail {
namespace {

using P = BodyProportions;
using Eigen::Vector3d;

/// SMPL-X hand groups (index, middle, pinky, ring, thumb) of the OpenPose fingers
/// (thumb, index, middle, ring, pinky).
constexpr std::array<int, kFingerCount> kSmplxFingerGroup = {4, 0, 1, 3, 2};

Vector3d Dir(const std::array<double, 3>& d) { return Vector3d(d[0], d[1], d[2]).normalized(); }

/// Places one hand: finger joints and tips from the wrist, hand coordinates (along, up,
/// across) mapped to the model frame for `side`.
void PlaceHand(int side, const ShapeKnobs& k, Skeleton* s) {
  const double sg = SideSign(side);
  const double length = HandProportions::kHandLength * Design::kStature * k.hand_scale;
  s->hand_length[side] = length;
  const int wrist = side == kLeft ? smplx::kLeftWrist : smplx::kRightWrist;
  const Vector3d origin = s->joints.col(wrist);
  const auto to_model = [&](const Vector3d& hand) { return Vector3d(sg * hand.x(), hand.y(), hand.z()); };
  for (int f = 0; f < kFingerCount; ++f) {
    const auto& b = HandDesign::kBase[f];
    Vector3d p = origin + length * to_model(Vector3d(b[0], b[1], b[2]));
    const Vector3d d = to_model(Dir(HandDesign::kDirection[f]));
    for (int seg = 0; seg < 3; ++seg) {
      s->joints.col(FingerJoint(side, f, seg)) = p;
      p += length * HandDesign::kLengths[f][seg] * d;
    }
    s->fingertips[side][f] = p;
  }
}

/// Places one leg and foot.
void PlaceLeg(int side, const ShapeKnobs& k, Skeleton* s) {
  using F = FootProportions;
  const double H = Design::kStature;
  const double sg = SideSign(side);
  const double ankle_h = P::kAnkleHeight * H;
  const double hip_h0 = P::kHipHeight * H;
  const double leg_scale = (s->hip_height - ankle_h) / (hip_h0 - ankle_h);
  const double knee_h = ankle_h + P::kShank * H * leg_scale;
  const double x = sg * (0.5 * P::kHipKeypointSpacing * H + k.hip);
  const int hip = side == kLeft ? smplx::kLeftHip : smplx::kRightHip;
  const int knee = side == kLeft ? smplx::kLeftKnee : smplx::kRightKnee;
  const int ankle = side == kLeft ? smplx::kLeftAnkle : smplx::kRightAnkle;
  const int foot = side == kLeft ? smplx::kLeftFoot : smplx::kRightFoot;
  s->joints.col(hip) = Vector3d(x, s->hip_height, 0.0);
  s->joints.col(knee) = Vector3d(x, knee_h, 0.0);
  s->joints.col(ankle) = Vector3d(x, ankle_h, 0.0);

  const double length = F::kFootLength * H * k.foot_scale;
  const double breadth = F::kFootBreadth * H;
  const double heel_z = -F::kAnkleFromHeel * length;
  const double toe_z = heel_z + length;
  const double sole = P::kSoleClearance * H;
  s->foot_length[side] = length;
  s->joints.col(foot) = Vector3d(x, F::kBallHeight * H, heel_z + F::kBallFromHeel * length);
  s->toe_tip[side] = Vector3d(x - sg * 0.05 * breadth, F::kBallHeight * H, toe_z);
  s->heel[side] = Vector3d(x, sole, heel_z);
  // The big toe lies medially, in line with the foot's inner edge; the small toe is
  // lateral and about 0.2 foot lengths shorter.
  s->big_toe[side] = Vector3d(x - sg * 0.25 * breadth, sole, toe_z);
  s->small_toe[side] = Vector3d(x + sg * 0.40 * breadth, sole, heel_z + 0.80 * length);
}

}  // namespace

ShapeKnobs KnobsFromBetas(const Eigen::Matrix<double, smplx::kShapeCount, 1>& b) {
  ShapeKnobs k;
  k.stature_scale = 1.0 + b(0) * Design::kStaturePerBeta / Design::kStature;
  k.leg = b(1) * Design::kLegPerBeta;
  k.shoulder = b(2) * Design::kShoulderPerBeta;
  k.hip = b(3) * Design::kHipPerBeta;
  k.arm_scale = 1.0 + b(4) * Design::kArmScalePerBeta;
  k.girth_scale = 1.0 + b(5) * Design::kGirthScalePerBeta;
  k.head_scale = 1.0 + b(6) * Design::kHeadScalePerBeta;
  k.hand_scale = 1.0 + b(7) * Design::kHandScalePerBeta;
  k.neck = b(8) * Design::kNeckPerBeta;
  k.foot_scale = 1.0 + b(9) * Design::kFootScalePerBeta;
  return k;
}

int FingerJoint(int side, int finger, int segment) {
  const int first = side == kLeft ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
  return first + 3 * kSmplxFingerGroup[finger] + segment;
}

Skeleton BuildSkeleton(const ShapeKnobs& k) {
  const double H = Design::kStature;
  Skeleton s;
  s.joints.setZero(3, smplx::kJointCount);
  s.hip_height = P::kHipHeight * H + k.leg;
  s.neck_height = P::kNeckHeight * H;
  s.shoulder_half_breadth = 0.5 * P::kShoulderWidth * H + k.shoulder;
  const double trunk = s.neck_height - s.hip_height;
  const double shoulder_h = s.neck_height - P::kShoulderDrop * H;

  s.joints.col(smplx::kPelvis) = Vector3d(0.0, s.hip_height, 0.0);
  const std::array<int, 3> spine = {smplx::kSpine1, smplx::kSpine2, smplx::kSpine3};
  for (int i = 0; i < 3; ++i) {
    s.joints.col(spine[i]) = Vector3d(0.0, s.hip_height + Design::kSpineFractions[i] * trunk, 0.0);
  }
  s.joints.col(smplx::kNeck) = Vector3d(0.0, s.neck_height, 0.0);
  for (int side : {kLeft, kRight}) {
    const double sg = SideSign(side);
    const bool left = side == kLeft;
    const double upper = P::kUpperArm * H * k.arm_scale;
    const double fore = P::kForearm * H * k.arm_scale;
    const double x = sg * s.shoulder_half_breadth;
    s.joints.col(left ? smplx::kLeftCollar : smplx::kRightCollar) =
        Vector3d(Design::kCollarFraction * x, shoulder_h, 0.0);
    s.joints.col(left ? smplx::kLeftShoulder : smplx::kRightShoulder) = Vector3d(x, shoulder_h, 0.0);
    s.joints.col(left ? smplx::kLeftElbow : smplx::kRightElbow) = Vector3d(x + sg * upper, shoulder_h, 0.0);
    s.joints.col(left ? smplx::kLeftWrist : smplx::kRightWrist) = Vector3d(x + sg * (upper + fore), shoulder_h, 0.0);
    PlaceLeg(side, k, &s);
    PlaceHand(side, k, &s);
  }

  // Head: the head joint at the skull base; jaw, eyes and everything of the face in the
  // head frame, scaled about the head joint.
  const double head_h = s.neck_height + (HeadProportions::kHeadJointHeight - P::kNeckHeight) * H + k.neck;
  s.head_origin = Vector3d(0.0, head_h, 0.0);
  s.head_scale = k.head_scale;
  s.joints.col(smplx::kHead) = s.head_origin;
  s.joints.col(smplx::kJaw) = HeadPoint(s, HeadDesign::JawJoint());
  s.joints.col(smplx::kLeftEye) = HeadPoint(s, HeadDesign::EyeCentre(kLeft));
  s.joints.col(smplx::kRightEye) = HeadPoint(s, HeadDesign::EyeCentre(kRight));

  // Default bone ends: the joint's first child; leaves and branch points overridden below.
  const auto& parents = smplx::Parents();
  for (int j = 0; j < smplx::kJointCount; ++j) s.bone_end[j] = s.joints.col(j);
  for (int j = smplx::kJointCount - 1; j > 0; --j) s.bone_end[parents[j]] = s.joints.col(j);
  s.bone_end[smplx::kPelvis] = s.joints.col(smplx::kSpine1);
  s.bone_end[smplx::kSpine3] = s.joints.col(smplx::kNeck);
  s.bone_end[smplx::kHead] = HeadPoint(s, HeadDesign::Top());
  s.bone_end[smplx::kJaw] = HeadPoint(s, FaceLandmarks()[8]);
  for (int side : {kLeft, kRight}) {
    const bool left = side == kLeft;
    s.bone_end[left ? smplx::kLeftEye : smplx::kRightEye] = HeadPoint(s, HeadDesign::Pupil(side));
    s.bone_end[left ? smplx::kLeftFoot : smplx::kRightFoot] = s.toe_tip[side];
    // The palm: wrist to the middle finger's knuckle.
    s.bone_end[left ? smplx::kLeftWrist : smplx::kRightWrist] = s.joints.col(FingerJoint(side, 2, 0));
    for (int f = 0; f < kFingerCount; ++f) s.bone_end[FingerJoint(side, f, 2)] = s.fingertips[side][f];
  }
  return s;
}

std::vector<Eigen::Vector3d> MarkerPositions(const Skeleton& s) {
  std::vector<Vector3d> m(kMarkerCount);
  for (int side : {kLeft, kRight}) {
    m[kMarkerEye + side] = HeadPoint(s, HeadDesign::Pupil(side));
    m[kMarkerEar + side] = HeadPoint(s, HeadDesign::Ear(side));
    m[kMarkerBigToe + side] = s.big_toe[side];
    m[kMarkerSmallToe + side] = s.small_toe[side];
    m[kMarkerHeel + side] = s.heel[side];
    for (int f = 0; f < kFingerCount; ++f) m[kMarkerFingertip + 5 * side + f] = s.fingertips[side][f];
  }
  const auto face = FaceLandmarks();
  for (int i = 0; i < 68; ++i) m[kMarkerFace + i] = HeadPoint(s, face[i]);
  return m;
}

std::vector<std::vector<SkinInfluence>> MarkerSkin() {
  std::vector<std::vector<SkinInfluence>> skin(kMarkerCount);
  for (int side : {kLeft, kRight}) {
    const bool left = side == kLeft;
    skin[kMarkerEye + side] = {{smplx::kHead, 1.0}};
    skin[kMarkerEar + side] = {{smplx::kHead, 1.0}};
    skin[kMarkerBigToe + side] = {{left ? smplx::kLeftFoot : smplx::kRightFoot, 1.0}};
    skin[kMarkerSmallToe + side] = {{left ? smplx::kLeftFoot : smplx::kRightFoot, 1.0}};
    skin[kMarkerHeel + side] = {{left ? smplx::kLeftAnkle : smplx::kRightAnkle, 1.0}};
    for (int f = 0; f < kFingerCount; ++f) skin[kMarkerFingertip + 5 * side + f] = {{FingerJoint(side, f, 2), 1.0}};
  }
  for (int i = 0; i < 68; ++i) {
    const double w = FaceJawWeight(i);
    auto& s = skin[kMarkerFace + i];
    if (w < 1.0) s.push_back({smplx::kHead, 1.0 - w});
    if (w > 0.0) s.push_back({smplx::kJaw, w});
  }
  return skin;
}

}  // namespace tcap::builtin_detail
