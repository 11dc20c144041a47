#include "fusion/quality/quality_json.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/io/io_error.h"
#include "common/parts/part_observation.h"

namespace tcap::quality {
namespace {

using nlohmann::json;

json Number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json Stats(const ErrorStats& s) {
  return {{"median_px", Number(s.median_px)}, {"p90_px", Number(s.p90_px)}, {"matched", s.matched},
          {"projected", s.projected}, {"match_rate", Number(s.match_rate())}};
}

json JointStats(const std::vector<ErrorStats>& joints, const std::vector<std::string>& names) {
  json out = json::array();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    json entry = Stats(joints[j]);
    entry["joint"] = names[j];
    out.push_back(entry);
  }
  return out;
}

json Reprojection(const QualityReport& r) {
  json cameras = json::array();
  for (const CameraReprojection& c : r.reprojection.cameras)
    cameras.push_back({{"camera", c.camera}, {"all", Stats(c.all)}, {"joints", JointStats(c.joints, r.joint_names)}});
  return {{"all", Stats(r.reprojection.all)}, {"cameras", cameras}, {"joints", JointStats(r.reprojection.joints, r.joint_names)}};
}

json Parts(const std::array<PartRate, kPartKinds>& parts) {
  json out = json::object();
  for (int k = 0; k < kPartKinds; ++k)
    out[std::string(BodyPartName(static_cast<BodyPart>(k)))] = {{"rate", Number(parts[k].rate)},
                                                               {"mean_views", Number(parts[k].mean_views)}};
  return out;
}

json Person(const TrackReport& t, const std::vector<std::string>& joint_names) {
  json runs = json::array(), bones = json::array(), symmetry = json::array(), joints = json::array();
  for (const auto& [first, last] : t.runs) runs.push_back({first, last});
  for (const BoneStats& b : t.bones)
    bones.push_back({{"bone", b.name}, {"samples", b.samples}, {"mean_m", Number(b.mean_m)}, {"std_m", Number(b.std_m)},
                     {"cv", Number(b.cv)}, {"face", b.face}});
  for (const SymmetryStats& s : t.symmetry)
    symmetry.push_back({{"left", s.left}, {"right", s.right}, {"samples", s.samples}, {"asymmetry", Number(s.asymmetry)}});
  for (std::size_t j = 0; j < t.joints.size(); ++j)
    joints.push_back({{"joint", joint_names[j]}, {"samples", t.joints[j].samples},
                      {"mean_acceleration", Number(t.joints[j].mean_acceleration)},
                      {"mean_speed", Number(t.joints[j].mean_speed)}});
  return {{"id", t.id},         {"frames", t.frames},
          {"first", t.first},   {"last", t.last},
          {"runs", runs},       {"median_bone_cv", Number(t.median_bone_cv)},
          {"median_body_bone_cv", Number(t.median_body_bone_cv)},
          {"bones", bones},     {"median_asymmetry", Number(t.median_asymmetry)},
          {"symmetry", symmetry}, {"mean_acceleration", Number(t.mean_acceleration)},
          {"mean_speed", Number(t.mean_speed)}, {"joints", joints},
          {"parts", Parts(t.parts)}};
}

json Summary(const QualityReport& r) {
  return {{"people", r.people.size()},
          {"main_id", r.main_id},
          {"main_id_fraction", Number(r.main_id_fraction())},
          {"person_fraction", Number(r.person_fraction())},
          {"reprojection_median_px", Number(r.reprojection.all.median_px)},
          {"reprojection_p90_px", Number(r.reprojection.all.p90_px)},
          {"reprojection_match_rate", Number(r.reprojection.all.match_rate())},
          {"median_bone_cv", Number(r.median_bone_cv)},
          {"median_body_bone_cv", Number(r.median_body_bone_cv)},
          {"main_id_median_bone_cv", Number(r.MainTrack() ? r.MainTrack()->median_bone_cv : std::nan(""))},
          {"median_asymmetry", Number(r.median_asymmetry)},
          {"mean_acceleration", Number(r.mean_acceleration)},
          {"parts", Parts(r.parts)}};
}

}  // namespace

std::string QualityReportJson(const QualityReport& r) {
  json people = json::array();
  for (const TrackReport& t : r.people) people.push_back(Person(t, r.joint_names));
  const QualityOptions& o = r.options;
  const json document = {
      {"layout", r.layout},
      {"cameras", r.camera_names},
      {"fps", r.fps > 0 ? json(r.fps) : json(nullptr)},
      {"frames", {{"count", r.frames}, {"first", r.first_frame}, {"last", r.last_frame},
                  {"with_person", r.frames_with_person}, {"main_id", r.main_id}, {"main_id_frames", r.main_id_frames}}},
      {"summary", Summary(r)},
      {"parts_recorded", r.parts_recorded},
      {"reprojection", Reprojection(r)},
      {"people", people},
      {"options", {{"gate_fraction", o.gate_fraction}, {"gate_min_px", o.gate_min_px},
                   {"min_candidate_score", o.min_candidate_score}, {"min_track_frames", o.min_track_frames}}}};
  return document.dump(2) + "\n";
}

void WriteQualityReportJson(const std::string& path, const QualityReport& report) {
  const std::filesystem::path file(path);
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(path);
  if (!out) throw IoError(path + ": cannot create the quality report (check the folder exists and is writable)");
  out << QualityReportJson(report);
  if (!out.flush()) throw IoError(path + ": cannot write the quality report (disk full?)");
}

}  // namespace tcap::quality
