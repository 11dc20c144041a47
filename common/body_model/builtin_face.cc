// The built-in model's schematic head and face: key head points, the 68 iBUG 300-W
// landmarks, their jaw weights and expression offsets, and the head mesh. All in the head
// frame: origin at the head joint, model axes (x left, y up, z forward), metres at the
// nominal head size; levels come from HeadProportions (anthropometry.h).

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "common/body_model/builtin_internal.h"

namespace tcap::builtin_detail {
namespace {

using Eigen::Vector3d;
using HP = HeadProportions;
constexpr double kH = Design::kStature;

/// Face levels (head-frame y, m).
struct FaceLevels {
  double eye = HeadDesign::Level(HP::kEyeHeight);
  double chin = HeadDesign::Level(HP::kChinHeight);
  double subnasale = chin + HP::kLowerFaceHeight * kH;
  double nasion = subnasale + HP::kNoseLength * kH;
  double stomion = subnasale - HP::kLowerFaceHeight * kH / 3.0;  // upper lip: a third of the lower face
  double top = HeadDesign::Level(1.0);
};

/// Depths (head-frame z, m) of the face surface.
constexpr double kNasionZ = 0.100;
constexpr double kSubnasaleZ = 0.100;
constexpr double kPupilZ = 0.090;
constexpr double kEyeCentreZ = 0.078;  // eyeball radius ~12 mm behind the cornea
constexpr double kTragionZ = 0.0;
constexpr double kChinZ = 0.083;

/// The cranium ellipsoid: centre and semi-axes (m). Its top is the vertex; it is as broad
/// as HeadProportions::kHeadBreadth and as long as kHeadLength.
Vector3d CraniumRadii() { return {0.5 * HP::kHeadBreadth * kH, 0.105, 0.5 * HP::kHeadLength * kH}; }
Vector3d CraniumCentre() { return {0.0, FaceLevels().top - CraniumRadii().y(), -0.005}; }
/// The lower face and jaw: a second ellipsoid under the cranium's front, reaching back
/// over the neck; the face landmarks lie on or just outside both.
const Vector3d kLowerFaceCentre(0.0, -0.022, 0.020);
const Vector3d kLowerFaceRadii(0.064, 0.047, 0.077);

/// A mirrored pair helper: x of the person's right (-) or left (+).
Vector3d Mirror(const Vector3d& p) { return {-p.x(), p.y(), p.z()}; }

/// t clamped to [0, 1].
double Clamp01(double t) { return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t); }

}  // namespace

Vector3d HeadDesign::EyeCentre(int side) {
  return {SideSign(side) * 0.5 * HP::kInterpupillary * kH, FaceLevels().eye, kEyeCentreZ};
}
Vector3d HeadDesign::Pupil(int side) {
  return {SideSign(side) * 0.5 * HP::kInterpupillary * kH, FaceLevels().eye, kPupilZ};
}
Vector3d HeadDesign::Ear(int side) {
  // OpenPose's ear keypoint sits on the auricle, a few millimetres outside the tragion;
  // the tragion lies about 1.5 cm below the pupils (the Frankfort plane).
  return {SideSign(side) * (0.5 * HP::kBitragionBreadth * kH + 0.005), FaceLevels().eye - 0.015, kTragionZ};
}
Vector3d HeadDesign::Top() { return {0.0, FaceLevels().top, CraniumCentre().z()}; }

std::array<Vector3d, 68> FaceLandmarks() {
  const FaceLevels L;
  std::array<Vector3d, 68> p;
  // 0-16 jaw contour, person's right ear to left ear through the chin (8): the lower half
  // of a squarish superellipse in the frontal plane, receding toward the ears.
  const double top = L.eye - 0.012, width = 0.070, height = top - L.chin, z_ear = 0.020;
  for (int i = 0; i <= 16; ++i) {
    const double phi = -0.5 * std::numbers::pi + i * std::numbers::pi / 16.0;
    const double s = std::sin(phi), c = std::abs(std::cos(phi));
    const double x = width * (s < 0 ? -1.0 : 1.0) * std::pow(std::abs(s), 0.77);
    p[i] = Vector3d(x, top - height * std::pow(c, 0.77), z_ear + (kChinZ - z_ear) * c * c);
  }
  // 17-21 right brow (outer to inner), 22-26 left brow (inner to outer).
  const std::array<Vector3d, 5> brow = {Vector3d(-0.056, 0.012, 0.068), Vector3d(-0.046, 0.019, 0.082),
                                        Vector3d(-0.034, 0.022, 0.092), Vector3d(-0.022, 0.021, 0.098),
                                        Vector3d(-0.011, 0.018, 0.101)};
  for (int i = 0; i < 5; ++i) {
    p[17 + i] = brow[i] + Vector3d(0.0, L.eye, 0.0);
    p[26 - i] = Mirror(p[17 + i]);
  }
  // 27-30 nose bridge, nasion to tip; 31-35 lower nose, right to left.
  const Vector3d tip(0.0, L.subnasale + 0.006, kSubnasaleZ + HP::kNoseProtrusion * kH);
  const Vector3d nasion(0.0, L.nasion, kNasionZ);
  for (int i = 0; i < 4; ++i) p[27 + i] = nasion + (tip - nasion) * (i / 3.0);
  p[31] = Vector3d(-0.017, L.subnasale + 0.004, kSubnasaleZ - 0.003);
  p[32] = Vector3d(-0.009, L.subnasale + 0.001, kSubnasaleZ + 0.004);
  p[33] = Vector3d(0.0, L.subnasale, kSubnasaleZ + 0.008);
  p[34] = Mirror(p[32]);
  p[35] = Mirror(p[31]);
  // 36-41 right eye (outer corner, upper lid outer, upper inner, inner corner, lower inner,
  // lower outer); 42-47 left eye (inner corner, upper inner, upper outer, outer corner,
  // lower outer, lower inner).
  const double outer = 0.5 * HP::kBiocularBreadth * kH, inner = 0.5 * HP::kIntercanthal * kH;
  const auto eye_point = [&](double t, double dy) {  // t: 0 inner corner .. 1 outer corner
    const double x = -(inner + t * (outer - inner));
    const double lid = dy == 0.0 ? 0.0 : 0.004;
    return Vector3d(x, L.eye + dy, 0.086 - 0.010 * t + lid);
  };
  p[36] = eye_point(1.0, 0.0);
  p[37] = eye_point(2.0 / 3.0, 0.0045);
  p[38] = eye_point(1.0 / 3.0, 0.0045);
  p[39] = eye_point(0.0, 0.0);
  p[40] = eye_point(1.0 / 3.0, -0.0035);
  p[41] = eye_point(2.0 / 3.0, -0.0035);
  const std::array<int, 6> mirror_eye = {39, 38, 37, 36, 41, 40};  // 42.. from these
  for (int i = 0; i < 6; ++i) p[42 + i] = Mirror(p[mirror_eye[i]]);
  // 48-59 outer lip from the right corner over the upper lip and back under the lower;
  // 60-67 inner lip likewise. Lips closed.
  const double corner = 0.5 * HP::kMouthWidth * kH, s = L.stomion;
  p[48] = Vector3d(-corner, s, 0.090);
  p[49] = Vector3d(-0.017, s + 0.007, 0.098);
  p[50] = Vector3d(-0.007, s + 0.011, 0.103);
  p[51] = Vector3d(0.0, s + 0.010, 0.104);
  p[52] = Mirror(p[50]);
  p[53] = Mirror(p[49]);
  p[54] = Mirror(p[48]);
  p[55] = Vector3d(0.017, s - 0.008, 0.097);
  p[56] = Vector3d(0.008, s - 0.012, 0.100);
  p[57] = Vector3d(0.0, s - 0.013, 0.101);
  p[58] = Mirror(p[56]);
  p[59] = Mirror(p[55]);
  p[60] = Vector3d(-0.021, s, 0.092);
  p[61] = Vector3d(-0.008, s + 0.0015, 0.100);
  p[62] = Vector3d(0.0, s + 0.0015, 0.101);
  p[63] = Mirror(p[61]);
  p[64] = Mirror(p[60]);
  p[65] = Vector3d(0.008, s - 0.0015, 0.100);
  p[66] = Vector3d(0.0, s - 0.0015, 0.101);
  p[67] = Mirror(p[65]);
  return p;
}

double FaceJawWeight(int i) {
  if (i >= 0 && i <= 16) {
    // The lower contour follows the jaw; towards the ears it blends into the head.
    constexpr std::array<double, 9> kFromEar = {0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0, 1.0, 1.0};
    return kFromEar[i <= 8 ? i : 16 - i];
  }
  if (i == 48 || i == 54 || i == 60 || i == 64) return 0.5;  // mouth corners
  if ((i >= 55 && i <= 59) || (i >= 65 && i <= 67)) return 1.0;  // lower lip, lower teeth line
  return 0.0;
}

Vector3d FaceExpressionOffset(int c, int i) {
  const auto p = FaceLandmarks();
  const double x = p[i].x();
  const double side = x > 1e-9 ? 1.0 : (x < -1e-9 ? -1.0 : 0.0);
  const bool mouth = i >= 48 && i <= 67;
  const bool corner = i == 48 || i == 54 || i == 60 || i == 64;
  const bool upper_lip = (i >= 49 && i <= 53) || (i >= 61 && i <= 63);
  const bool lower_lip = (i >= 55 && i <= 59) || (i >= 65 && i <= 67);
  const bool brow = i >= 17 && i <= 26;
  const bool inner_brow = i == 20 || i == 21 || i == 22 || i == 23;
  switch (c) {
    case 0:  // smile: corners out and up, lips stretched, lower lids raised a little
      if (corner) return {0.006 * side, 0.005, -0.002};
      if (mouth) return {0.003 * side, 0.002, 0.0};
      if (i == 40 || i == 41 || i == 46 || i == 47) return {0.0, 0.001, 0.0};
      return Vector3d::Zero();
    case 1:  // mouth open: lips apart (the jaw joint opens the jaw itself)
      if (upper_lip) return {0.0, i >= 61 ? 0.004 : 0.003, 0.0};
      if (lower_lip) return {0.0, i >= 65 ? -0.007 : -0.005, 0.0};
      return Vector3d::Zero();
    case 2:  // pucker: lips gather toward the centre and push forward
      if (mouth) return {-0.35 * x, -0.2 * (p[i].y() - FaceLevels().stomion), 0.007};
      return Vector3d::Zero();
    case 3:  // brow raise
      if (brow) return {0.0, inner_brow ? 0.007 : 0.005, 0.0};
      if (i == 37 || i == 38 || i == 43 || i == 44) return {0.0, 0.001, 0.0};
      return Vector3d::Zero();
    case 4:  // brow furrow: inner brows down and together
      if (brow) return {inner_brow ? -0.003 * side : -0.001 * side, inner_brow ? -0.004 : -0.0015, 0.0};
      return Vector3d::Zero();
    case 5:  // blink left: the person's left upper lid closes onto the lower
      if (i == 43 || i == 44) return {0.0, -0.0065, 0.0};
      if (i == 46 || i == 47) return {0.0, 0.0015, 0.0};
      return Vector3d::Zero();
    case 6:  // blink right
      if (i == 37 || i == 38) return {0.0, -0.0065, 0.0};
      if (i == 40 || i == 41) return {0.0, 0.0015, 0.0};
      return Vector3d::Zero();
    case 7:  // frown: mouth corners down
      if (corner) return {0.0, -0.005, 0.0};
      if (i == 49 || i == 53 || i == 55 || i == 59) return {0.0, -0.002, 0.0};
      if (i == 57) return {0.0, 0.001, 0.0};
      return Vector3d::Zero();
    case 8:  // cheek puff: the cheeks (contour 2-6, 10-14) bulge outward, lips forward
      if ((i >= 2 && i <= 6) || (i >= 10 && i <= 14)) return {0.006 * side, 0.0, 0.002};
      if (mouth) return {0.0, 0.0, 0.003};
      return Vector3d::Zero();
    case 9:  // mouth shift toward the person's left (+x)
      if (mouth) return {0.006, 0.0, 0.0};
      return Vector3d::Zero();
    default:
      return Vector3d::Zero();
  }
}

void BuildHeadMesh(const Skeleton& s, MeshBuild* mesh) {
  const auto ellipsoid = [&](const Vector3d& centre, const Vector3d& radii, int longitudes, int latitudes) {
    std::vector<Ring> rings;
    for (int k = 1; k <= latitudes; ++k) {
      const double theta = -0.5 * std::numbers::pi + k * std::numbers::pi / (latitudes + 1);
      const Vector3d c = centre + Vector3d(0.0, radii.y() * std::sin(theta), 0.0);
      rings.push_back(MakeRing(HeadPoint(s, c), Vector3d::UnitY(), Vector3d::UnitX(),
                               s.head_scale * radii.x() * std::cos(theta), s.head_scale * radii.z() * std::cos(theta)));
    }
    return AddTube(rings, longitudes, HeadPoint(s, centre - Vector3d(0.0, radii.y(), 0.0)),
                   HeadPoint(s, centre + Vector3d(0.0, radii.y(), 0.0)), -1, mesh);
  };
  const auto set_skin = [&](int first, const auto& jaw_weight) {
    for (int v = first; v < static_cast<int>(mesh->vertices.size()); ++v) {
      const Vector3d local = (mesh->vertices[v] - s.head_origin) / s.head_scale;
      const double w = jaw_weight(local);
      auto& skin = mesh->explicit_skin[v];
      skin.clear();
      if (w < 1.0) skin.push_back({smplx::kHead, 1.0 - w});
      if (w > 0.0) skin.push_back({smplx::kJaw, w});
    }
  };
  const int cranium = ellipsoid(CraniumCentre(), CraniumRadii(), Design::kHeadLongitudes, Design::kHeadLatitudes);
  set_skin(cranium, [](const Vector3d&) { return 0.0; });
  // The lower face: below the mouth it follows the jaw, fading out toward the back.
  const int lower = ellipsoid(kLowerFaceCentre, kLowerFaceRadii, Design::kHeadLongitudes - 4, 6);
  const double stomion = FaceLevels().stomion;
  set_skin(lower, [&](const Vector3d& p) {
    return Clamp01((stomion - p.y()) / 0.02 + 0.5) * Clamp01((p.z() - 0.005) / 0.03);
  });
  // The nose: a short wedge just under the bridge line (landmarks 27-30 stay on top).
  const auto face = FaceLandmarks();
  const Vector3d axis = (face[30] - face[27]).normalized();
  const Vector3d inward = Vector3d::UnitX().cross(axis).normalized();  // into the face
  const Vector3d root = face[27] + 0.008 * inward, tip = face[30] + 0.006 * inward;
  std::vector<Ring> rings;
  for (double t : {0.0, 0.5, 0.85}) {
    rings.push_back(MakeRing(HeadPoint(s, root + t * (tip - root)), axis, Vector3d::UnitX(),
                             s.head_scale * (0.007 + 0.009 * t), s.head_scale * 0.006));
  }
  const int nose = AddTube(rings, 6, HeadPoint(s, root - 0.004 * axis), HeadPoint(s, tip), -1, mesh);
  set_skin(nose, [](const Vector3d&) { return 0.0; });
}

}  // namespace tcap::builtin_detail
