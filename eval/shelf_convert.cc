#include "eval/shelf_convert.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/skeleton/body25.h"

namespace tcap {
namespace {

using namespace body25;

// BODY_25 source of every SHELF15 joint that is copied (FORMAT.md 7); -1 = synthesised head.
constexpr int kShelfFromBody25[15] = {kRAnkle, kRKnee, kRHip,  kLHip,   kLKnee, kLAnkle, kRWrist, kRElbow,
                                      kRShoulder, kLShoulder, kLElbow, kLWrist, -1, -1, kMidHip};

// Anthropometric offsets that move a fallback origin to roughly where the ear centre is.
// They only matter when ears are missing, and are deliberately rough.
constexpr double kEyesInFrontOfEars = 0.08;   // m, eye centre ahead of the ear centre
constexpr double kNoseInFrontOfEars = 0.10;   // m, nose tip ahead of the ear centre
constexpr double kHalfEarSpan = 0.075;        // m, ear to the ear centre
constexpr double kEarsAboveNeck = 0.20;       // m, ear centre above the OpenPose neck
constexpr double kDegenerate = 1e-9;

void CheckJoints(const Skeleton3D& s) {
  if (s.joints.cols() < 19)
    throw std::invalid_argument("BODY_25 skeleton needs at least 19 joints, got " + std::to_string(s.joints.cols()));
}

bool Has(const Skeleton3D& s, int j) { return s.joints(3, j) > 0.0 && s.joints.col(j).head<3>().allFinite(); }
Eigen::Vector3d P(const Skeleton3D& s, int j) { return s.joints.col(j).head<3>(); }

// Normalised v, or nullopt when v is (numerically) zero.
std::optional<Eigen::Vector3d> Unit(const Eigen::Vector3d& v) {
  const double n = v.norm();
  if (!(n > kDegenerate)) return std::nullopt;
  return v / n;
}

// v with its component along unit `axis` removed, normalised.
std::optional<Eigen::Vector3d> Orthogonal(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return Unit(v - v.dot(axis) * axis);
}

// The torso face direction of FORMAT.md 7: (Neck - MidHip) x (RShoulder - LShoulder).
std::optional<Eigen::Vector3d> TorsoFaceDir(const Skeleton3D& s, bool require_present) {
  if (require_present && !(Has(s, kNeck) && Has(s, kMidHip) && Has(s, kRShoulder) && Has(s, kLShoulder))) return std::nullopt;
  return Unit((P(s, kNeck) - P(s, kMidHip)).cross(P(s, kRShoulder) - P(s, kLShoulder)));
}

/// Which of the joints the head frame is built from a skeleton has.
struct HeadJoints {
  bool ears, eyes, nose, neck, torso;
  explicit HeadJoints(const Skeleton3D& s)
      : ears(Has(s, kREar) && Has(s, kLEar)),
        eyes(Has(s, kREye) && Has(s, kLEye)),
        nose(Has(s, kNose)),
        neck(Has(s, kNeck)),
        torso(neck && Has(s, kMidHip)) {}
};

/// The torso's up (MidHip to Neck), or world z without a usable torso.
Eigen::Vector3d TorsoUp(const Skeleton3D& s, const HeadJoints& has) {
  return has.torso ? Unit(P(s, kNeck) - P(s, kMidHip)).value_or(Eigen::Vector3d::UnitZ()) : Eigen::Vector3d::UnitZ();
}

/// Lateral axis towards the person's left; ears first since that is the head's own axis,
/// then eyes, then shoulders.
std::optional<Eigen::Vector3d> LateralAxis(const Skeleton3D& s, const HeadJoints& has) {
  std::optional<Eigen::Vector3d> left;
  if (has.ears) left = Unit(P(s, kLEar) - P(s, kREar));
  if (!left && has.eyes) left = Unit(P(s, kLEye) - P(s, kREye));
  if (!left && Has(s, kRShoulder) && Has(s, kLShoulder)) left = Unit(P(s, kLShoulder) - P(s, kRShoulder));
  return left;
}

/// The provisional head origin from the best joints there are (`*source` says which), or
/// nullopt when there is nothing to build a head from. Eye and nose origins still sit in
/// front of the ear centre.
std::optional<Eigen::Vector3d> ProvisionalOrigin(const Skeleton3D& s, const HeadJoints& has,
                                                 const std::optional<Eigen::Vector3d>& left,
                                                 const Eigen::Vector3d& torso_up, HeadOriginSource* source) {
  Eigen::Vector3d origin;
  if (has.ears) {
    *source = HeadOriginSource::kEars, origin = 0.5 * (P(s, kREar) + P(s, kLEar));
  } else if (has.eyes) {
    *source = HeadOriginSource::kEyes, origin = 0.5 * (P(s, kREye) + P(s, kLEye));
  } else if (has.nose) {
    *source = HeadOriginSource::kNose, origin = P(s, kNose);
  } else if (Has(s, kREar) || Has(s, kLEar)) {
    *source = HeadOriginSource::kOneEar;
    const bool right = Has(s, kREar);
    origin = P(s, right ? kREar : kLEar);
    if (left) origin += (right ? kHalfEarSpan : -kHalfEarSpan) * *left;
  } else if (has.neck) {
    *source = HeadOriginSource::kNeck, origin = P(s, kNeck) + kEarsAboveNeck * torso_up;
  } else {
    return std::nullopt;
  }
  return origin;
}

/// Forward: where the face points from `o`, from the face joints relative to the back of the
/// head (those that did not give the origin), else from the lateral axis or the torso;
/// always orthogonalised to `up`.
Eigen::Vector3d FaceForward(const Skeleton3D& s, const HeadJoints& has, HeadOriginSource source,
                            const std::optional<Eigen::Vector3d>& left, const Eigen::Vector3d& o,
                            const Eigen::Vector3d& up) {
  std::optional<Eigen::Vector3d> fwd;
  if (has.nose && source != HeadOriginSource::kNose) fwd = Orthogonal(P(s, kNose) - o, up);
  if (!fwd && has.eyes && source != HeadOriginSource::kEyes) fwd = Orthogonal(0.5 * (P(s, kREye) + P(s, kLEye)) - o, up);
  if (!fwd && left) fwd = Orthogonal(left->cross(up), up);  // left x up = forward
  if (!fwd) if (auto t = TorsoFaceDir(s, true)) fwd = Orthogonal(*t, up);
  return fwd.value_or(up.unitOrthogonal());
}

/// The head's own up: perpendicular to the lateral axis, away from the neck; the torso up
/// when the neck is missing or gave the origin.
Eigen::Vector3d HeadUp(const Skeleton3D& s, const HeadJoints& has, HeadOriginSource source,
                       const std::optional<Eigen::Vector3d>& left, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& torso_up) {
  if (!has.neck || source == HeadOriginSource::kNeck) return torso_up;
  const Eigen::Vector3d away = origin - P(s, kNeck);
  return (left ? Orthogonal(away, *left) : Unit(away)).value_or(torso_up);
}

}  // namespace

const char* HeadModelKindName(HeadModelKind kind) { return kind == HeadModelKind::kReference ? "reference" : "frame"; }

std::optional<HeadModelKind> ParseHeadModelKind(std::string_view name) {
  if (name == "reference") return HeadModelKind::kReference;
  if (name == "frame") return HeadModelKind::kHeadFrame;
  return std::nullopt;
}

HeadFrame ComputeHeadFrame(const Skeleton3D& s, double up_blend) {
  CheckJoints(s);
  HeadFrame f;
  const HeadJoints has(s);
  const Eigen::Vector3d torso_up = TorsoUp(s, has);
  const std::optional<Eigen::Vector3d> left = LateralAxis(s, has);
  std::optional<Eigen::Vector3d> origin = ProvisionalOrigin(s, has, left, torso_up, &f.source);
  if (!origin) return f;  // nothing to build a head from: kNone, origin at 0, scored as wrong
  const auto forward = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& up) {
    return FaceForward(s, has, f.source, left, o, up);
  };
  // Eye and nose origins sit in front of the ear centre: push them back first, so that the
  // head up axis below is not tilted forward by the offset.
  if (f.source == HeadOriginSource::kEyes) *origin -= kEyesInFrontOfEars * forward(*origin, torso_up);
  if (f.source == HeadOriginSource::kNose) *origin -= kNoseInFrontOfEars * forward(*origin, torso_up);
  // Up: the head's own up blended with the torso up; the head axis alone is noisy when the
  // ears are poorly triangulated.
  const Eigen::Vector3d head_up = HeadUp(s, has, f.source, left, *origin, torso_up);
  f.up = Unit(up_blend * head_up + (1.0 - up_blend) * torso_up).value_or(torso_up);
  f.forward = forward(*origin, f.up);
  f.origin = *origin;
  f.complete = has.ears && has.nose && has.torso;
  return f;
}

Shelf15Pose Body25ToShelf15(const Skeleton3D& s, HeadModelKind kind, const HeadModel& model,
                            const ShelfJointOffsets& offsets) {
  CheckJoints(s);
  Shelf15Pose out;
  for (int i = 0; i < 15; ++i)
    if (kShelfFromBody25[i] >= 0) out.col(i) = P(s, kShelfFromBody25[i]);
  if (kind == HeadModelKind::kReference) {
    // FORMAT.md 7, verbatim: joints are used as stored; a degenerate torso gives faceDir 0.
    const Eigen::Vector3d face = TorsoFaceDir(s, false).value_or(Eigen::Vector3d::Zero());
    const Eigen::Vector3d shoulders = 0.5 * (P(s, kRShoulder) + P(s, kLShoulder));
    const Eigen::Vector3d ears = 0.5 * (P(s, kREar) + P(s, kLEar));
    out.col(12) = shoulders + 0.5 * (ears - shoulders);
    out.col(13) = out.col(12) + 0.125 * face + 0.145 * Eigen::Vector3d::UnitZ();
  } else {
    const Eigen::Vector3d torso = P(s, kNeck) - P(s, kMidHip);
    if (s.joints(3, kNeck) > 0 && s.joints(3, kMidHip) > 0 && torso.norm() > 1e-6) {
      const Eigen::Vector3d down = -torso.normalized();
      for (int i : {2, 3, 14}) out.col(i) += offsets.hip_down * down;  // RHip, LHip, pelvis
      for (int i : {8, 9}) out.col(i) += offsets.shoulder_down * down;  // RShoulder, LShoulder
    }
    const HeadFrame f = ComputeHeadFrame(s, model.up_blend);
    out.col(12) = f.origin + model.bottom_up * f.up + model.bottom_forward * f.forward;
    out.col(13) = f.origin + model.top_up * f.up + model.top_forward * f.forward;
  }
  return out;
}

std::vector<double> DefaultHeadBlendWeights() { return {0.0, 0.25, 0.5, 0.75, 1.0}; }

HeadModelFit FitHeadModelToPoses(const std::vector<std::pair<Skeleton3D, Shelf15Pose>>& matched,
                                 const std::vector<double>& blends) {
  if (blends.empty()) throw std::invalid_argument("FitHeadModel: no blend weights to try");
  // Decide the sample set once (it does not depend on the blend): complete frames if any.
  std::vector<int> use;
  for (int pass = 0; pass < 2 && use.empty(); ++pass) {
    for (int k = 0; k < static_cast<int>(matched.size()); ++k) {
      const HeadFrame f = ComputeHeadFrame(matched[k].first, 0.5);
      if (f.source != HeadOriginSource::kNone && (pass == 1 || f.complete)) use.push_back(k);
    }
  }
  if (use.empty()) throw std::invalid_argument("FitHeadModel: no matched pair has usable head joints");

  HeadModelFit best;
  double best_sse = std::numeric_limits<double>::infinity();
  const double n = static_cast<double>(use.size());
  for (double w : blends) {
    std::vector<HeadFrame> frames;
    frames.reserve(use.size());
    double bu = 0, bf = 0, tu = 0, tf = 0;
    for (int k : use) {
      frames.push_back(ComputeHeadFrame(matched[k].first, w));
      const HeadFrame& f = frames.back();
      const Eigen::Vector3d db = matched[k].second.col(12) - f.origin, dt = matched[k].second.col(13) - f.origin;
      bu += db.dot(f.up), bf += db.dot(f.forward), tu += dt.dot(f.up), tf += dt.dot(f.forward);
    }
    HeadModel m{w, bu / n, bf / n, tu / n, tf / n};
    double sse_b = 0, sse_t = 0;
    for (int i = 0; i < static_cast<int>(use.size()); ++i) {
      const HeadFrame& f = frames[i];
      const Shelf15Pose& g = matched[use[i]].second;
      sse_b += (g.col(12) - (f.origin + m.bottom_up * f.up + m.bottom_forward * f.forward)).squaredNorm();
      sse_t += (g.col(13) - (f.origin + m.top_up * f.up + m.top_forward * f.forward)).squaredNorm();
    }
    best.rms_by_blend.emplace_back(w, std::sqrt((sse_b + sse_t) / (2.0 * n)));
    if (sse_b + sse_t < best_sse) {
      best_sse = sse_b + sse_t;
      best.model = m;
      best.rms_bottom = std::sqrt(sse_b / n);
      best.rms_top = std::sqrt(sse_t / n);
    }
  }
  best.samples = static_cast<int>(use.size());
  return best;
}

}  // namespace tcap
