#include "fusion/output/smpl_writer.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>

#include "common/io/io_error.h"
#include "common/io/json_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

// Field sizes of one person (flat arrays, or the single row of EasyMocap's [[...]] arrays).
constexpr size_t kBodyPoseSize = 3 * smplx::kBodyPoseJointCount;  // 63
constexpr size_t kHandPoseSize = 3 * smplx::kHandJointCount;      // 45

/// "[index]" (built by appending: GCC 12 warns falsely (-Wrestrict) on "[" + to_string).
std::string Index(size_t i) {
  std::string s = "[";
  s += std::to_string(i);
  s += "]";
  return s;
}

/// "<path>: [p] (id <id>).<field>: <what>" for writer errors.
[[noreturn]] void WriteError(const std::string& path, size_t p, int id, const std::string& field,
                             const std::string& what) {
  throw IoError(path + ": " + Index(p) + " (id " + std::to_string(id) + ")." + field + ": " + what);
}

/// The values of `v` as a JSON array; non-finite values are an error naming the field.
template <typename Vector>
ordered_json Array(const Vector& v, const std::string& path, size_t p, int id, const std::string& field) {
  ordered_json a = ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      WriteError(path, p, id, field + Index(static_cast<size_t>(i)), "non-finite value; JSON cannot hold NaN or inf");
    }
    a.push_back(v[i]);
  }
  return a;
}

/// EasyMocap's [[...]] nesting of a per-frame vector.
ordered_json Row(ordered_json array) { return ordered_json::array({std::move(array)}); }

ordered_json PersonJson(const FittedPerson& person, const std::string& path, size_t p) {
  const BodyModelParams& q = person.params;
  const int id = person.id;
  if (person.joints.rows() != 3 || person.joints.cols() != smplx::kJointCount) {
    WriteError(path, p, id, "joints3d",
               "expected the 3 x 55 posed SMPL-X joints, found " + std::to_string(person.joints.rows()) + " x " +
                   std::to_string(person.joints.cols()));
  }
  const Eigen::Vector3d th = EasyMocapTh(q, person.joints.col(0));
  Eigen::Matrix<double, kSmplxFullPoseSize, 1> poses;
  for (int j = 0; j < smplx::kJointCount; ++j) poses.segment<3>(3 * j) = q.pose.col(j);
  poses.head<3>().setZero();  // the global rotation lives in Rh

  ordered_json out;
  out["id"] = id;
  out["Rh"] = Row(Array(q.pose.col(0), path, p, id, "Rh[0]"));
  out["Th"] = Row(Array(th, path, p, id, "Th[0]"));
  out["poses"] = Row(Array(poses, path, p, id, "poses[0]"));
  out["shapes"] = Row(Array(q.betas, path, p, id, "shapes[0]"));
  out["expression"] = Row(Array(q.expression, path, p, id, "expression[0]"));
  out["global_orient"] = Array(q.pose.col(0), path, p, id, "global_orient");
  out["body_pose"] = Array(q.body_pose(), path, p, id, "body_pose");
  out["left_hand_pose"] = Array(q.left_hand_pose(), path, p, id, "left_hand_pose");
  out["right_hand_pose"] = Array(q.right_hand_pose(), path, p, id, "right_hand_pose");
  out["jaw_pose"] = Array(q.pose.col(smplx::kJaw), path, p, id, "jaw_pose");
  out["leye_pose"] = Array(q.pose.col(smplx::kLeftEye), path, p, id, "leye_pose");
  out["reye_pose"] = Array(q.pose.col(smplx::kRightEye), path, p, id, "reye_pose");
  out["betas"] = Array(q.betas, path, p, id, "betas");
  out["transl"] = Array(q.transl, path, p, id, "transl");
  ordered_json joints = ordered_json::array();
  for (int j = 0; j < smplx::kJointCount; ++j) {
    joints.push_back(Array(person.joints.col(j), path, p, id, "joints3d" + Index(static_cast<size_t>(j))));
  }
  out["joints3d"] = std::move(joints);
  if (!person.keypoints.empty()) {
    ordered_json keypoints = ordered_json::array();
    for (size_t k = 0; k < person.keypoints.size(); ++k) {
      keypoints.push_back(Array(person.keypoints[k], path, p, id, "keypoints3d" + Index(k)));
    }
    out["keypoints3d"] = std::move(keypoints);
  }
  return out;
}

/// Writes `text` to `path` through a temporary file in the same folder and a rename, which
/// POSIX makes atomic: readers see the old file or the new one, never a partial one.
void WriteAtomically(const std::string& path, const std::string& text) {
  static std::atomic<unsigned> counter{0};
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open the temporary file " + temp + " for writing");
    out << text;
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temp, ignored);
      throw IoError(path + ": write error in the temporary file " + temp + " (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw IoError(path + ": cannot rename the temporary file " + temp + " into place: " + ec.message());
  }
}

/// The member `key` of `person`, or an IoError naming it.
const json& Member(const json& person, const char* key, const std::string& path, const std::string& where,
                   const char* meaning) {
  const auto it = person.find(key);
  if (it == person.end()) throw IoError(path + ": " + where + ": missing field \"" + key + "\" (" + meaning + ")");
  return *it;
}

/// A flat array of exactly `size` finite numbers.
Eigen::VectorXd ReadVector(const json& person, const char* key, size_t size, const std::string& path,
                           const std::string& where, const char* meaning) {
  const std::vector<double> v =
      detail::ReadNumberArray(Member(person, key, path, where, meaning), path, where + "." + key, {size}, meaning);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// EasyMocap's [[...]]: a list holding one array of exactly `size` finite numbers.
Eigen::VectorXd ReadRow(const json& person, const char* key, size_t size, const std::string& path,
                        const std::string& where, const char* meaning) {
  const json& value = Member(person, key, path, where, meaning);
  const std::string field = where + "." + key;
  if (!value.is_array() || value.size() != 1) {
    throw IoError(path + ": " + field + ": expected a list holding one array of " + std::to_string(size) +
                  " numbers (EasyMocap's [[...]] layout; " + meaning + "), found " + detail::JsonPreview(value));
  }
  const std::vector<double> v = detail::ReadNumberArray(value[0], path, field + "[0]", {size}, meaning);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

FittedPerson ReadPerson(const json& person, const std::string& path, const std::string& where) {
  if (!person.is_object()) throw IoError(path + ": " + where + ": expected an object, found " + detail::JsonPreview(person));
  FittedPerson out;
  const long long id = detail::ReadInteger(Member(person, "id", path, where, "the person's integer track id"), path,
                                           where + ".id");
  if (id < -1 || id > 1'000'000'000) throw IoError(path + ": " + where + ".id: " + std::to_string(id) + " is out of range");
  out.id = static_cast<int>(id);

  // EasyMocap's fields: derived from the others, checked for shape only.
  ReadRow(person, "Rh", 3, path, where, "global orientation, axis-angle");
  ReadRow(person, "Th", 3, path, where, "EasyMocap translation, m");
  ReadRow(person, "poses", kSmplxFullPoseSize, path, where, "SMPL-X full pose without the global rotation");
  ReadRow(person, "shapes", smplx::kShapeCount, path, where, "shape coefficients");

  BodyModelParams& q = out.params;
  q.pose.col(0) = ReadVector(person, "global_orient", 3, path, where, "axis-angle, rad");
  q.SetJoints(1, ReadVector(person, "body_pose", kBodyPoseSize, path, where, "joints 1..21, axis-angle"));
  q.SetJoints(smplx::kLeftHandFirstJoint,
              ReadVector(person, "left_hand_pose", kHandPoseSize, path, where, "joints 25..39, axis-angle"));
  q.SetJoints(smplx::kRightHandFirstJoint,
              ReadVector(person, "right_hand_pose", kHandPoseSize, path, where, "joints 40..54, axis-angle"));
  q.pose.col(smplx::kJaw) = ReadVector(person, "jaw_pose", 3, path, where, "axis-angle, rad");
  q.pose.col(smplx::kLeftEye) = ReadVector(person, "leye_pose", 3, path, where, "axis-angle, rad");
  q.pose.col(smplx::kRightEye) = ReadVector(person, "reye_pose", 3, path, where, "axis-angle, rad");
  q.betas = ReadVector(person, "betas", smplx::kShapeCount, path, where, "shape coefficients");
  q.transl = ReadVector(person, "transl", 3, path, where, "m");
  q.expression = ReadRow(person, "expression", smplx::kExpressionCount, path, where, "expression coefficients");

  const json& joints = Member(person, "joints3d", path, where, "the 55 posed SMPL-X joints, [x, y, z] each");
  if (!joints.is_array() || joints.size() != smplx::kJointCount) {
    throw IoError(path + ": " + where + ".joints3d: expected a list of 55 [x, y, z] rows, found " +
                  detail::JsonPreview(joints));
  }
  out.joints.resize(3, smplx::kJointCount);
  for (size_t j = 0; j < joints.size(); ++j) {
    const std::vector<double> row =
        detail::ReadNumberArray(joints[j], path, where + ".joints3d" + Index(j), {3}, "x, y, z in m");
    out.joints.col(static_cast<Eigen::Index>(j)) << row[0], row[1], row[2];
  }

  const auto kp = person.find("keypoints3d");
  if (kp != person.end()) {
    if (!kp->is_array()) {
      throw IoError(path + ": " + where + ".keypoints3d: expected a list of [x, y, z, c] rows, found " +
                    detail::JsonPreview(*kp));
    }
    for (size_t k = 0; k < kp->size(); ++k) {
      const std::vector<double> row =
          detail::ReadNumberArray((*kp)[k], path, where + ".keypoints3d" + Index(k), {4}, "x, y, z, confidence");
      out.keypoints.emplace_back(row[0], row[1], row[2], row[3]);
    }
  }
  return out;
}

}  // namespace

std::string SmplFramePath(const std::string& dir, int frame) {
  if (frame < 0) throw IoError(dir + ": SMPL frame " + std::to_string(frame) + " is negative");
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.json", frame);
  return (fs::path(dir) / "smpl" / name).string();
}

Eigen::Vector3d EasyMocapTh(const BodyModelParams& params, const Eigen::Vector3d& posed_pelvis) {
  // The root rotation turns about the rest pelvis J0, so the posed pelvis is J0 + transl.
  const Eigen::Vector3d rest_pelvis = posed_pelvis - params.transl;
  const Eigen::Vector3d axis_angle = params.pose.col(0);
  const double angle = axis_angle.norm();
  const Eigen::Matrix3d R =
      angle < 1e-12 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
  return params.transl + rest_pelvis - R * rest_pelvis;
}

void WriteSmplFrame(const std::string& dir, int frame, const std::vector<FittedPerson>& people) {
  const std::string path = SmplFramePath(dir, frame);
  // Build and check everything first, so that bad input leaves no file behind.
  std::string text = "[";
  std::set<int> ids;
  for (size_t p = 0; p < people.size(); ++p) {
    if (!ids.insert(people[p].id).second) WriteError(path, p, people[p].id, "id", "id used by an earlier person");
    text += p == 0 ? "\n" : ",\n";
    text += PersonJson(people[p], path, p).dump();
  }
  text += "\n]\n";
  const fs::path folder = fs::path(path).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw IoError(path + ": cannot create the folder " + folder.string() + ": " + ec.message());
  WriteAtomically(path, text);
}

std::vector<FittedPerson> ReadSmplFrame(const std::string& path) {
  const json doc = detail::LoadJsonFile(path);
  if (!doc.is_array()) {
    throw IoError(path + ": expected a JSON list of people ({\"id\", \"Rh\", \"Th\", \"poses\", ...}), found " +
                  detail::JsonPreview(doc));
  }
  std::vector<FittedPerson> people;
  people.reserve(doc.size());
  std::set<int> ids;
  for (size_t p = 0; p < doc.size(); ++p) {
    const std::string where = Index(p);
    people.push_back(ReadPerson(doc[p], path, where));
    if (!ids.insert(people.back().id).second) {
      throw IoError(path + ": " + where + ".id: id " + std::to_string(people.back().id) + " is used twice");
    }
  }
  return people;
}

}  // namespace tcap
