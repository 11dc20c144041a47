// Hand and face part observations <-> tcap_PartObservations (declared in convert.h).

#include <cmath>
#include <string>

#include "common/dds/convert.h"

namespace tcap::dds {
namespace {

// Three parts (two hands, a face) for each of convert.cc's kMaxPersons: more means a
// corrupt or hostile sample, refused before anything is allocated for it.
constexpr size_t kMaxParts = 3 * 1024;
// Values of a regressed hand pose: 15 joints x axis-angle (SMPL-X hand order).
constexpr size_t kHandPoseValues = 45;
// Values of a regressed global orientation: one axis-angle.
constexpr size_t kOrientationValues = 3;

/// Throws MalformedSample "<type>: <what>".
[[noreturn]] void Malformed(const std::string& type, const std::string& what) {
  throw MalformedSample(type + ": " + what);
}

/// "PartObservations (camera C, frame F)", the prefix of every error about a sample.
std::string TypeOf(const Header& header) {
  return "PartObservations (camera " + std::to_string(header.camera_id) + ", frame " +
         std::to_string(header.frame_id) + ")";
}

/// "part i", the prefix of every error about one observation.
std::string PartField(size_t index) { return "part " + std::to_string(index); }

/// Refuses `v` when it is NaN, infinite, or too large to travel as a 32-bit float.
void CheckFinite(double v, const std::string& type, const std::string& field) {
  if (!std::isfinite(static_cast<float>(v))) Malformed(type, field + " is not finite (as a 32-bit float)");
}

/// Refuses `v` when it is not finite or outside [0, 1] (scores and confidences).
void CheckUnit(double v, const std::string& type, const std::string& field) {
  CheckFinite(v, type, field);
  if (v < 0.0 || v > 1.0) Malformed(type, field + ": " + std::to_string(v) + " is outside [0, 1]");
}

/// The error for a keypoint list of the wrong length.
std::string KeypointCountError(const std::string& field, BodyPart part, size_t count) {
  return field + " keypoints: " + std::to_string(count) + " keypoints, a " + std::string(BodyPartName(part)) +
         " has " + std::to_string(BodyPartKeypointCount(part));
}

/// The error for a pose of the wrong length.
std::string PoseCountError(const std::string& field, size_t count) {
  return field + " pose: " + std::to_string(count) + " values, expected " + std::to_string(kHandPoseValues) +
         " (15 joints x axis-angle) or none";
}

/// Whether `part` is one of the BodyPart enumerators (a cast integer may be anything).
bool KnownPart(BodyPart part) {
  return part == BodyPart::kLeftHand || part == BodyPart::kRightHand || part == BodyPart::kFace;
}

/// The wire enumerator of a (known) part.
tcap_PartKind KindToWire(BodyPart part) {
  switch (part) {
    case BodyPart::kLeftHand: return tcap_PART_HAND_LEFT;
    case BodyPart::kRightHand: return tcap_PART_HAND_RIGHT;
    case BodyPart::kFace: return tcap_PART_FACE;
  }
  return tcap_PART_FACE;  // unreachable: ValidatePartObservations refused unknown parts
}

/// The part of a received wire enumerator. @throws MalformedSample for an unknown value.
BodyPart KindFromWire(tcap_PartKind kind, const std::string& type, const std::string& field) {
  switch (kind) {
    case tcap_PART_HAND_LEFT: return BodyPart::kLeftHand;
    case tcap_PART_HAND_RIGHT: return BodyPart::kRightHand;
    case tcap_PART_FACE: return BodyPart::kFace;
  }
  Malformed(type, field + " kind: " + std::to_string(static_cast<int>(kind)) +
                      " is not PART_HAND_LEFT, PART_HAND_RIGHT or PART_FACE");
}

/// Checks one observation (see ValidatePartObservations); `field` is "part i".
void ValidatePart(const PartObservation& p, const Header& header, const std::string& type, const std::string& field) {
  if (p.view != header.camera_id)
    Malformed(type, field + " view: " + std::to_string(p.view) + ", expected the header's camera " +
                        std::to_string(header.camera_id));
  if (!KnownPart(p.part))
    Malformed(type, field + " kind: " + std::to_string(static_cast<int>(p.part)) + " is not a known part");
  if (p.person_id < -1) Malformed(type, field + " person_id: " + std::to_string(p.person_id) + " is below -1");

  CheckFinite(p.box.x, type, field + " box x");
  CheckFinite(p.box.y, type, field + " box y");
  CheckFinite(p.box.width, type, field + " box width");
  CheckFinite(p.box.height, type, field + " box height");
  CheckFinite(p.box.x + p.box.width, type, field + " box x_max");
  CheckFinite(p.box.y + p.box.height, type, field + " box y_max");
  if (p.box.width < 0 || p.box.height < 0)
    Malformed(type, field + " box: width " + std::to_string(p.box.width) + " and height " +
                        std::to_string(p.box.height) + " must not be negative");

  if (p.keypoints.cols() != BodyPartKeypointCount(p.part))
    Malformed(type, KeypointCountError(field, p.part, static_cast<size_t>(p.keypoints.cols())));
  for (Eigen::Index k = 0; k < p.keypoints.cols(); ++k) {
    const std::string kp = field + " keypoint " + std::to_string(k);
    CheckFinite(p.keypoints(0, k), type, kp + " x");
    CheckFinite(p.keypoints(1, k), type, kp + " y");
    CheckUnit(p.keypoints(2, k), type, kp + " score");
  }

  const size_t pose = static_cast<size_t>(p.regressed_pose.size());
  if (pose != 0 && pose != kHandPoseValues) Malformed(type, PoseCountError(field, pose));
  for (size_t i = 0; i < pose; ++i)
    CheckFinite(p.regressed_pose(static_cast<Eigen::Index>(i)), type, field + " pose value " + std::to_string(i));
  for (int i = 0; i < 3; ++i)
    CheckFinite(p.regressed_orientation(i), type, field + " orientation value " + std::to_string(i));

  CheckUnit(p.zeta, type, field + " zeta");
  CheckUnit(p.xi, type, field + " xi");
}

}  // namespace

void ValidatePartObservations(const PartObservationsMessage& m) {
  const std::string type = TypeOf(m.header);
  if (m.parts.size() > kMaxParts)
    Malformed(type, "parts: " + std::to_string(m.parts.size()) + " observations, at most " + std::to_string(kMaxParts));
  for (size_t i = 0; i < m.parts.size(); ++i) ValidatePart(m.parts[i], m.header, type, PartField(i));
}

Owned<tcap_PartObservations> ToWire(const PartObservationsMessage& m) {
  ValidatePartObservations(m);
  Owned<tcap_PartObservations> out;  // frees whatever was allocated if a later step throws
  ToWire(m.header, &out->header);
  tcap_PartObservation* parts = AllocSequence(&out->parts, m.parts.size());
  for (size_t i = 0; i < m.parts.size(); ++i) {
    const PartObservation& p = m.parts[i];
    tcap_PartObservation& w = parts[i];
    w.person_id = p.person_id;
    w.kind = KindToWire(p.part);
    w.box = tcap_Box2D{static_cast<float>(p.box.x), static_cast<float>(p.box.y),
                       static_cast<float>(p.box.x + p.box.width), static_cast<float>(p.box.y + p.box.height)};
    tcap_Keypoint2D* keypoints = AllocSequence(&w.keypoints, static_cast<size_t>(p.keypoints.cols()));
    for (Eigen::Index k = 0; k < p.keypoints.cols(); ++k)
      keypoints[k] = tcap_Keypoint2D{static_cast<float>(p.keypoints(0, k)), static_cast<float>(p.keypoints(1, k)),
                                     static_cast<float>(p.keypoints(2, k))};
    float* pose = AllocSequence(&w.pose, static_cast<size_t>(p.regressed_pose.size()));
    for (Eigen::Index k = 0; k < p.regressed_pose.size(); ++k) pose[k] = static_cast<float>(p.regressed_pose(k));
    w.zeta = static_cast<float>(p.zeta);
    w.xi = static_cast<float>(p.xi);
    // An orientation only means something next to a regressed pose; a non-zero one is sent
    // regardless so that nothing the edge set is lost.
    const bool has_orientation = p.regressed_pose.size() > 0 || !p.regressed_orientation.isZero(0.0);
    float* orientation = AllocSequence(&w.orientation, has_orientation ? kOrientationValues : 0);
    if (has_orientation)
      for (int k = 0; k < 3; ++k) orientation[k] = static_cast<float>(p.regressed_orientation(k));
  }
  return out;
}

PartObservationsMessage FromWire(const tcap_PartObservations& s) {
  PartObservationsMessage m;
  m.header = FromWire(s.header);
  const std::string type = TypeOf(m.header);
  const auto parts = View(s.parts);
  // Bound every allocation by what a valid sample can hold before trusting a length.
  if (parts.size() > kMaxParts)
    Malformed(type, "parts: " + std::to_string(parts.size()) + " observations, at most " + std::to_string(kMaxParts));
  m.parts.reserve(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) {
    const tcap_PartObservation& w = parts[i];
    const std::string field = PartField(i);
    PartObservation p;
    p.view = m.header.camera_id;
    p.person_id = w.person_id;
    p.part = KindFromWire(w.kind, type, field);

    const auto keypoints = View(w.keypoints);
    if (keypoints.size() != static_cast<size_t>(BodyPartKeypointCount(p.part)))
      Malformed(type, KeypointCountError(field, p.part, keypoints.size()));
    const auto pose = View(w.pose);
    if (!pose.empty() && pose.size() != kHandPoseValues) Malformed(type, PoseCountError(field, pose.size()));
    const auto orientation = View(w.orientation);
    if (!orientation.empty() && orientation.size() != kOrientationValues)
      Malformed(type, field + " orientation: " + std::to_string(orientation.size()) +
                          " values, expected 3 (axis-angle) or none");

    p.box.x = w.box.x_min;
    p.box.y = w.box.y_min;
    p.box.width = static_cast<double>(w.box.x_max) - static_cast<double>(w.box.x_min);
    p.box.height = static_cast<double>(w.box.y_max) - static_cast<double>(w.box.y_min);
    p.keypoints.resize(3, static_cast<Eigen::Index>(keypoints.size()));
    for (size_t k = 0; k < keypoints.size(); ++k)
      p.keypoints.col(static_cast<Eigen::Index>(k)) << keypoints[k].x, keypoints[k].y, keypoints[k].score;
    p.regressed_pose.resize(static_cast<Eigen::Index>(pose.size()));
    for (size_t k = 0; k < pose.size(); ++k) p.regressed_pose(static_cast<Eigen::Index>(k)) = pose[k];
    if (!orientation.empty()) p.regressed_orientation << orientation[0], orientation[1], orientation[2];
    p.zeta = w.zeta;
    p.xi = w.xi;
    m.parts.push_back(std::move(p));
  }
  ValidatePartObservations(m);
  return m;
}

}  // namespace tcap::dds
