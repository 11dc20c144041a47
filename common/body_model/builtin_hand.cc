// The built-in model's hand mesh: a flat rounded box for the palm and a capsule along each
// finger's joints, sized from HandDesign (builtin_internal.h).

#include <Eigen/Geometry>

#include "common/body_model/builtin_internal.h"

namespace tcap::builtin_detail {
namespace {

using Eigen::Vector3d;

/// The palm: a rounded box from the wrist to just past the knuckles, thumb side forward.
void AddPalm(int side, const Skeleton& s, MeshBuild* mesh) {
  const bool left = side == kLeft;
  const double sg = SideSign(side);
  const double hl = s.hand_length[side];
  const Vector3d wrist = s.joints.col(left ? smplx::kLeftWrist : smplx::kRightWrist);
  // (along, half-breadth across, half-thickness, across centre), fractions of hand length.
  struct PalmStation {
    double along, half_breadth, half_thickness, across;
  };
  const std::vector<PalmStation> stations = {{-0.03, 0.14, 0.075, 0.0}, {0.08, 0.18, 0.085, 0.03},
                                             {0.20, 0.21, 0.085, 0.02}, {0.33, 0.235, 0.08, 0.0},
                                             {0.43, 0.245, 0.065, -0.005}};
  const Vector3d along(sg, 0.0, 0.0);
  std::vector<Ring> rings;
  for (const PalmStation& st : stations) {
    rings.push_back(MakeRing(wrist + hl * (st.along * along + Vector3d(0.0, 0.0, st.across)), along,
                             Vector3d::UnitZ(), hl * st.half_breadth, hl * st.half_thickness, 4.0));
  }
  const int thumb1 = FingerJoint(side, 0, 0);
  std::vector<int> joints = {left ? smplx::kLeftWrist : smplx::kRightWrist, thumb1};
  for (int f = 1; f < kFingerCount; ++f) joints.push_back(FingerJoint(side, f, 0));
  const int group = mesh->AddGroup(joints);
  AddTube(rings, Design::kPalmRing, wrist + hl * (-0.06 * along), wrist + hl * (0.47 * along), group, mesh);
}

/// One finger (or the thumb): a capsule through its three joints to the tip, tapering.
void AddFinger(int side, int finger, const Skeleton& s, MeshBuild* mesh) {
  const double hl = s.hand_length[side];
  const double r = hl * HandDesign::kRadius[finger];
  std::vector<Vector3d> chain;
  for (int seg = 0; seg < 3; ++seg) chain.push_back(s.joints.col(FingerJoint(side, finger, seg)));
  chain.push_back(s.fingertips[side][finger]);
  const Vector3d dir = (chain[3] - chain[0]).normalized();
  // Rings: u toward the back of the hand (+y, made orthogonal to the finger by MakeRing)
  // with the thinner radius, v across.
  const Vector3d reference = Vector3d::UnitY();
  // (segment, t, radius factor)
  struct FingerStation {
    int segment;
    double t, scale;
  };
  const bool thumb = finger == 0;
  const std::vector<FingerStation> stations = {
      {0, thumb ? 0.15 : -0.15, thumb ? 1.1 : 1.0}, {0, 0.5, thumb ? 1.0 : 0.97}, {1, 0.0, 0.92}, {1, 0.5, 0.88},
      {2, 0.0, 0.85},                                {2, 0.5, 0.8},                 {2, 0.85, 0.7}};
  std::vector<Ring> rings;
  for (const FingerStation& st : stations) {
    const Vector3d a = chain[st.segment], b = chain[st.segment + 1];
    rings.push_back(MakeRing(a + st.t * (b - a), (b - a).normalized(), reference, 0.85 * st.scale * r, st.scale * r));
  }
  std::vector<int> joints = {side == kLeft ? smplx::kLeftWrist : smplx::kRightWrist};
  for (int seg = 0; seg < 3; ++seg) joints.push_back(FingerJoint(side, finger, seg));
  const int group = mesh->AddGroup(joints);
  const Vector3d base = rings.front().centre - 0.6 * r * dir;
  AddTube(rings, Design::kFingerRing, base, chain[3], group, mesh);
}

}  // namespace

void BuildHandMesh(const Skeleton& s, MeshBuild* mesh) {
  for (int side : {kLeft, kRight}) {
    AddPalm(side, s, mesh);
    for (int f = 0; f < kFingerCount; ++f) AddFinger(side, f, s, mesh);
  }
}

}  // namespace tcap::builtin_detail
