// The built-in model's coarse body mesh: the tube primitive, the trunk, neck, arms, legs
// and feet, and distance-based skinning. Radii come from the girth proportions
// (anthropometry.h), shaped by hand at a few stations along each segment.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/body_model/builtin_internal.h"

namespace tcap::builtin_detail {
namespace {

using Eigen::Vector3d;
using G = GirthProportions;
constexpr double kH = Design::kStature;

/// Radius (m) of a circumference given as a fraction of stature.
constexpr double Radius(double circumference) { return circumference * kH / (2.0 * std::numbers::pi); }

/// sign(v) |v|^e: the superellipse profile.
double SignedPow(double v, double e) { return (v < 0 ? -1.0 : 1.0) * std::pow(std::abs(v), e); }

/// Distance from p to the segment [a, b].
double SegmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 < 1e-18 ? 0.0 : std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// A station along a joint chain: segment `segment` (from chain[segment] to
/// chain[segment + 1]) at fraction `t`, with radii (ru, rv) and centre offset (m).
struct Station {
  int segment;
  double t;
  double ru, rv;
  Vector3d offset = Vector3d::Zero();
};

/// Rings at `stations` along the polyline `chain`, u from `reference`, radii scaled by `girth`.
std::vector<Ring> ChainRings(const std::vector<Vector3d>& chain, const std::vector<Station>& stations,
                             const Vector3d& reference, double girth, double exponent = 2.0) {
  std::vector<Ring> rings;
  for (const Station& st : stations) {
    const Vector3d a = chain[st.segment], b = chain[st.segment + 1];
    rings.push_back(MakeRing(a + st.t * (b - a) + st.offset, (b - a).normalized(), reference, girth * st.ru,
                             girth * st.rv, exponent));
  }
  return rings;
}

/// The trunk: an elliptic tube from below the crotch to the neck base. Stations are
/// fractions t of the MidHip-to-neck height; half-breadth and half-depth at each.
void AddTrunk(const Skeleton& s, const ShapeKnobs& k, MeshBuild* mesh) {
  struct TrunkStation {
    double t, half_breadth, half_depth, z;
  };
  const double hip = 0.5 * G::kHipBreadth * kH, waist = 0.5 * G::kWaistBreadth * kH;
  const double chest = 0.5 * G::kChestBreadth * kH, chest_depth = 0.5 * G::kChestDepth * kH;
  const double waist_depth = 0.5 * G::kWaistDepth * kH;
  const std::vector<TrunkStation> stations = {
      {-0.17, 0.72 * hip, 0.80 * waist_depth, -0.005}, {-0.08, 0.97 * hip, 0.95 * waist_depth, -0.010},
      {0.00, hip, waist_depth, -0.010},                {0.15, 0.97 * hip, 0.97 * waist_depth, 0.0},
      {0.30, waist, 0.93 * waist_depth, 0.0},          {0.45, 1.02 * waist, 0.93 * chest_depth, 0.005},
      {0.60, 1.05 * chest, 0.98 * chest_depth, 0.010}, {0.72, 1.07 * chest, chest_depth, 0.010},
      {0.84, 1.10 * chest, 0.93 * chest_depth, 0.0},   {0.93, 1.05 * chest, 0.78 * chest_depth, -0.005},
      {0.99, 0.75 * chest, 0.60 * chest_depth, -0.010}};
  const double trunk = s.neck_height - s.hip_height;
  std::vector<Ring> rings;
  for (const TrunkStation& st : stations) {
    // Hip breadth widens the pelvis, fading out by the waist; shoulder breadth widens the
    // upper chest, fading in from the lower chest.
    const double hip_share = std::clamp(1.0 - st.t / 0.3, 0.0, 1.0);
    const double shoulder_share = 0.8 * std::clamp((st.t - 0.6) / 0.24, 0.0, 1.0);
    const double half_breadth = st.half_breadth + hip_share * k.hip + shoulder_share * k.shoulder;
    rings.push_back(MakeRing(Vector3d(0.0, s.hip_height + st.t * trunk, st.z), Vector3d::UnitY(),
                             Vector3d::UnitX(), k.girth_scale * half_breadth, k.girth_scale * st.half_depth, 2.3));
  }
  const int group = mesh->AddGroup({smplx::kPelvis, smplx::kSpine1, smplx::kSpine2, smplx::kSpine3, smplx::kNeck,
                                    smplx::kLeftCollar, smplx::kRightCollar, smplx::kLeftHip, smplx::kRightHip});
  AddTube(rings, Design::kTorsoRing, Vector3d(0.0, s.hip_height - 0.20 * trunk, -0.005),
          Vector3d(0.0, s.hip_height + 1.02 * trunk, -0.01), group, mesh);
}

/// The neck: from inside the trunk up into the head.
void AddNeck(const Skeleton& s, const ShapeKnobs& k, MeshBuild* mesh) {
  const double r = Radius(G::kNeckCircumference);
  const Vector3d base(0.0, s.neck_height - 0.05, -0.01), top = s.head_origin + Vector3d(0.0, 0.03, 0.0);
  std::vector<Ring> rings;
  for (double t : {0.0, 0.3, 0.6, 0.85, 1.0}) {
    const double scale = t < 0.1 ? 1.15 : 1.0;  // flares into the shoulders
    rings.push_back(MakeRing(base + t * (top - base), Vector3d::UnitY(), Vector3d::UnitX(),
                             k.girth_scale * scale * 0.95 * r, k.girth_scale * scale * r));
  }
  const int group = mesh->AddGroup({smplx::kSpine3, smplx::kNeck, smplx::kHead});
  AddTube(rings, Design::kNeckRing, base - Vector3d(0.0, 0.01, 0.0), top + Vector3d(0.0, 0.01, 0.0), group, mesh);
}

/// One arm: from deep inside the trunk (near the collar joint, so that no shape opens a gap)
/// to just past the wrist.
void AddArm(int side, const Skeleton& s, const ShapeKnobs& k, MeshBuild* mesh) {
  const bool left = side == kLeft;
  const int collar = left ? smplx::kLeftCollar : smplx::kRightCollar;
  const int shoulder = left ? smplx::kLeftShoulder : smplx::kRightShoulder;
  const int elbow = left ? smplx::kLeftElbow : smplx::kRightElbow;
  const int wrist = left ? smplx::kLeftWrist : smplx::kRightWrist;
  const std::vector<Vector3d> chain = {s.joints.col(collar), s.joints.col(shoulder), s.joints.col(elbow),
                                       s.joints.col(wrist)};
  const double upper = Radius(G::kUpperArmCircumference), fore = Radius(G::kForearmCircumference);
  const double wrist_r = Radius(G::kWristCircumference);
  // (segment, t, ru = forward half-depth, rv = vertical half-thickness)
  const std::vector<Station> stations = {
      {0, 0.15, 1.1 * upper, 1.1 * upper},   {0, 0.55, 1.2 * upper, 1.2 * upper},
      {1, 0.0, 1.25 * upper, 1.2 * upper},   {1, 0.25, 1.05 * upper, upper},
      {1, 0.6, upper, 0.95 * upper},         {1, 0.92, 0.9 * fore, 0.85 * fore}, {2, 0.05, 0.95 * fore, 0.9 * fore},
      {2, 0.25, fore, 0.95 * fore},          {2, 0.6, 0.85 * fore, 0.75 * fore}, {2, 0.93, 1.15 * wrist_r, 0.75 * wrist_r},
      {2, 1.0, 1.15 * wrist_r, 0.7 * wrist_r}};
  const double sg = SideSign(side);
  const int group = mesh->AddGroup({smplx::kSpine3, collar, shoulder, elbow, wrist});
  AddTube(ChainRings(chain, stations, Vector3d::UnitZ(), k.girth_scale), Design::kLimbRing,
          chain[0] + Vector3d(0.05 * sg * (chain[1] - chain[0]).norm(), 0.0, 0.0),
          chain[3] + Vector3d(0.012 * sg, 0.0, 0.0), group, mesh);
}

/// One leg: from inside the pelvis to just below the ankle (the foot covers the rest).
void AddLeg(int side, const Skeleton& s, const ShapeKnobs& k, MeshBuild* mesh) {
  const bool left = side == kLeft;
  const int hip = left ? smplx::kLeftHip : smplx::kRightHip;
  const int knee = left ? smplx::kLeftKnee : smplx::kRightKnee;
  const int ankle = left ? smplx::kLeftAnkle : smplx::kRightAnkle;
  const std::vector<Vector3d> chain = {s.joints.col(hip) + Vector3d(0.0, 0.04, 0.0), s.joints.col(hip),
                                       s.joints.col(knee), s.joints.col(ankle)};
  const double thigh = 0.85 * Radius(G::kThighCircumference), knee_r = Radius(G::kKneeCircumference);
  const double calf = Radius(G::kCalfCircumference), ankle_r = Radius(G::kAnkleCircumference);
  const Vector3d back(0.0, 0.0, -0.012);  // the calf bulges backward
  // (segment, t, ru = forward half-depth, rv = sideways half-breadth)
  const std::vector<Station> stations = {
      {0, 0.5, 0.95 * thigh, 0.9 * thigh},     {1, 0.0, thigh, 0.95 * thigh},
      {1, 0.3, 0.95 * thigh, 0.9 * thigh},     {1, 0.65, 0.82 * thigh, 0.78 * thigh},
      {1, 0.92, knee_r, 0.95 * knee_r},        {2, 0.0, 0.95 * knee_r, 0.9 * knee_r},
      {2, 0.25, calf, 0.92 * calf, back},      {2, 0.5, 0.92 * calf, 0.85 * calf, 0.5 * back},
      {2, 0.8, 0.75 * calf, 0.65 * calf},      {2, 1.0, 1.05 * ankle_r, 0.95 * ankle_r}};
  const int group = mesh->AddGroup({smplx::kPelvis, hip, knee, ankle});
  AddTube(ChainRings(chain, stations, Vector3d::UnitZ(), k.girth_scale), Design::kLimbRing, chain[0],
          chain[3] - Vector3d(0.0, 0.015, 0.0), group, mesh);
}

/// One foot: a rounded box from the heel to the toe tip, flat on the floor.
void AddFoot(int side, const Skeleton& s, MeshBuild* mesh) {
  const bool left = side == kLeft;
  const double sg = SideSign(side);
  const int ankle = left ? smplx::kLeftAnkle : smplx::kRightAnkle;
  const Vector3d a = s.joints.col(ankle);
  const double length = s.foot_length[side], breadth = FootProportions::kFootBreadth * kH;
  const double heel_z = s.heel[side].z();
  // (fraction of length from the heel, half-breadth / breadth, bottom, top (m))
  struct FootStation {
    double s, half_breadth, bottom, top;
  };
  const std::vector<FootStation> stations = {{0.03, 0.28, 0.004, 0.070}, {0.12, 0.33, 0.0, 0.095},
                                             {0.30, 0.37, 0.0, 0.098},   {0.50, 0.43, 0.0, 0.070},
                                             {0.70, 0.50, 0.0, 0.045},   {0.85, 0.47, 0.002, 0.034},
                                             {0.95, 0.38, 0.004, 0.027}};
  std::vector<Ring> rings;
  for (const FootStation& st : stations) {
    // The foot's axis turns slightly inward toward the big toe.
    const Vector3d centre(a.x() - sg * 0.1 * breadth * st.s, 0.5 * (st.bottom + st.top), heel_z + st.s * length);
    rings.push_back(MakeRing(centre, Vector3d::UnitZ(), Vector3d::UnitX(), st.half_breadth * breadth,
                             0.5 * (st.top - st.bottom), 4.0));
  }
  const int group = mesh->AddGroup({ankle, left ? smplx::kLeftFoot : smplx::kRightFoot});
  AddTube(rings, Design::kFootRing, Vector3d(a.x(), 0.035, heel_z), s.toe_tip[side] - Vector3d(0.0, 0.01, 0.0),
          group, mesh);
}

}  // namespace

Ring MakeRing(const Vector3d& centre, const Vector3d& axis, const Vector3d& reference, double ru, double rv,
              double exponent) {
  Ring r;
  r.centre = centre;
  r.u = (reference - reference.dot(axis) * axis).normalized();
  r.v = axis.cross(r.u).normalized();
  r.ru = ru;
  r.rv = rv;
  r.exponent = exponent;
  return r;
}

int AddTube(const std::vector<Ring>& rings, int segments, const Vector3d& start_cap, const Vector3d& end_cap,
            int group, MeshBuild* mesh) {
  const int first = static_cast<int>(mesh->vertices.size());
  for (const Ring& r : rings) {
    for (int i = 0; i < segments; ++i) {
      const double t = 2.0 * std::numbers::pi * i / segments;
      const double e = 2.0 / r.exponent;
      mesh->vertices.push_back(r.centre + r.ru * SignedPow(std::cos(t), e) * r.u + r.rv * SignedPow(std::sin(t), e) * r.v);
    }
  }
  const int start = static_cast<int>(mesh->vertices.size());
  mesh->vertices.push_back(start_cap);
  mesh->vertices.push_back(end_cap);
  const int count = static_cast<int>(mesh->vertices.size()) - first;
  mesh->group.insert(mesh->group.end(), count, group);
  mesh->explicit_skin.resize(mesh->vertices.size());

  const size_t first_face = mesh->faces.size();
  const auto at = [&](int ring, int i) { return first + ring * segments + (i % segments); };
  const int n = static_cast<int>(rings.size());
  for (int ring = 0; ring + 1 < n; ++ring) {
    for (int i = 0; i < segments; ++i) {
      mesh->faces.emplace_back(at(ring, i), at(ring, i + 1), at(ring + 1, i));
      mesh->faces.emplace_back(at(ring, i + 1), at(ring + 1, i + 1), at(ring + 1, i));
    }
  }
  for (int i = 0; i < segments; ++i) {
    mesh->faces.emplace_back(start, at(0, i + 1), at(0, i));
    mesh->faces.emplace_back(start + 1, at(n - 1, i), at(n - 1, i + 1));
  }
  // Orient outward: the signed volume of a closed surface is positive for outward normals.
  Vector3d centroid = Vector3d::Zero();
  for (int v = first; v < first + count; ++v) centroid += mesh->vertices[v];
  centroid /= count;
  double volume = 0.0;
  for (size_t f = first_face; f < mesh->faces.size(); ++f) {
    const Eigen::Vector3i& t = mesh->faces[f];
    volume += (mesh->vertices[t(0)] - centroid)
                  .dot((mesh->vertices[t(1)] - centroid).cross(mesh->vertices[t(2)] - centroid));
  }
  if (volume < 0.0) {
    for (size_t f = first_face; f < mesh->faces.size(); ++f) std::swap(mesh->faces[f](1), mesh->faces[f](2));
  }
  return first;
}

void BuildBodyMesh(const Skeleton& s, const ShapeKnobs& k, MeshBuild* mesh) {
  AddTrunk(s, k, mesh);
  AddNeck(s, k, mesh);
  for (int side : {kLeft, kRight}) {
    AddArm(side, s, k, mesh);
    AddLeg(side, s, k, mesh);
    AddFoot(side, s, mesh);
  }
}

std::vector<std::vector<SkinInfluence>> SkinMesh(const Skeleton& s, const MeshBuild& mesh) {
  std::vector<std::vector<SkinInfluence>> skin(mesh.vertices.size());
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (mesh.group[v] < 0) {
      skin[v] = mesh.explicit_skin[v];
      continue;
    }
    std::vector<SkinInfluence> w;
    for (int j : mesh.groups[mesh.group[v]]) {
      const double d = std::max(SegmentDistance(mesh.vertices[v], s.joints.col(j), s.bone_end[j]), 1e-4);
      w.push_back({j, std::pow(d, -Design::kSkinPower)});
    }
    std::sort(w.begin(), w.end(), [](const SkinInfluence& a, const SkinInfluence& b) { return a.weight > b.weight; });
    if (static_cast<int>(w.size()) > Design::kSkinMaxInfluences) w.resize(Design::kSkinMaxInfluences);
    double sum = 0.0;
    for (const SkinInfluence& i : w) sum += i.weight;
    std::erase_if(w, [&](const SkinInfluence& i) { return i.weight < Design::kSkinMinWeight * sum; });
    sum = 0.0;
    for (const SkinInfluence& i : w) sum += i.weight;
    for (SkinInfluence& i : w) i.weight /= sum;
    skin[v] = std::move(w);
  }
  return skin;
}

}  // namespace tcap::builtin_detail
