#include "fusion/quality/quality_report.h"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "fusion/quality/bone_statistics.h"
#include "fusion/quality/motion_statistics.h"
#include "fusion/quality/part_rates.h"
#include "fusion/quality/reprojection_error.h"
#include "fusion/quality/sample_statistics.h"
#include "fusion/quality/track_samples.h"

namespace tcap::quality {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Ratio(std::size_t a, std::size_t b) { return b == 0 ? kNaN : static_cast<double>(a) / static_cast<double>(b); }

void CheckFrame(const QualityInputs& inputs, std::size_t f) {
  const QualityFrame& frame = inputs.frames[f];
  const std::string where = "quality report: frame " + std::to_string(frame.frame_id) + ": ";
  if (f > 0 && frame.frame_id <= inputs.frames[f - 1].frame_id)
    throw std::invalid_argument(where + "frames must be in strictly increasing frame id");
  if (!frame.views.empty() && frame.views.size() != inputs.cameras.size())
    throw std::invalid_argument(where + "detections of " + std::to_string(frame.views.size()) + " views for " +
                                std::to_string(inputs.cameras.size()) + " cameras");
  for (std::size_t v = 0; v < frame.views.size(); ++v)
    if (const auto error = DetectionsShapeError(frame.views[v], inputs.layout))
      throw std::invalid_argument(where + "view " + std::to_string(v) + ": " + *error);
  std::set<int> ids;
  for (const Skeleton3D& person : frame.people) {
    if (person.joints.cols() != inputs.layout.joint_count())
      throw std::invalid_argument(where + "person " + std::to_string(person.id) + " has " +
                                  std::to_string(person.joints.cols()) + " joints, the layout " +
                                  std::to_string(inputs.layout.joint_count()));
    if (!ids.insert(person.id).second)
      throw std::invalid_argument(where + "person id " + std::to_string(person.id) + " appears twice");
  }
}

/// The median CV of the measured `bones` (with or without the face bones).
double MedianCv(const std::vector<BoneStats>& bones, bool with_face) {
  std::vector<double> cvs;
  for (const BoneStats& b : bones)
    if (std::isfinite(b.cv) && (with_face || !b.face)) cvs.push_back(b.cv);
  return Median(cvs);
}

TrackReport MeasureTrack(const QualityInputs& inputs, const TrackSamples& track) {
  TrackReport t;
  t.id = track.id;
  t.frames = track.frame_ids.size();
  t.first = track.frame_ids.front();
  t.last = track.frame_ids.back();
  t.runs = ConsecutiveRuns(track.frame_ids);
  t.bones = MeasureBones(inputs.layout, track);
  std::vector<double> asymmetries;
  t.median_bone_cv = MedianCv(t.bones, true);
  t.median_body_bone_cv = MedianCv(t.bones, false);
  t.symmetry = MeasureSymmetry(inputs.layout, track);
  for (const SymmetryStats& s : t.symmetry)
    if (std::isfinite(s.asymmetry)) asymmetries.push_back(s.asymmetry);
  t.median_asymmetry = Median(asymmetries);
  t.joints = MeasureMotion(track, inputs.layout.joint_count(), inputs.fps);
  const JointMotion pooled = PoolMotion(t.joints);
  t.mean_acceleration = pooled.mean_acceleration;
  t.mean_speed = pooled.mean_speed;
  t.parts = MeasurePartRates(inputs, track);
  return t;
}

/// The run's pooled figures (QualityReport::median_bone_cv ...) and its main id.
void Pool(QualityReport* report) {
  std::vector<double> asymmetries;
  std::vector<BoneStats> bones;
  std::vector<JointMotion> motion;
  std::vector<std::array<PartRate, kPartKinds>> parts;
  std::vector<std::size_t> frames;
  for (const TrackReport& t : report->people) {
    parts.push_back(t.parts);
    frames.push_back(t.frames);
    if (t.frames > report->main_id_frames) {
      report->main_id = t.id;
      report->main_id_frames = t.frames;
    }
    if (static_cast<int>(t.frames) < report->options.min_track_frames) continue;
    bones.insert(bones.end(), t.bones.begin(), t.bones.end());
    for (const SymmetryStats& s : t.symmetry)
      if (std::isfinite(s.asymmetry)) asymmetries.push_back(s.asymmetry);
    motion.insert(motion.end(), t.joints.begin(), t.joints.end());
  }
  report->median_bone_cv = MedianCv(bones, true);
  report->median_body_bone_cv = MedianCv(bones, false);
  report->median_asymmetry = Median(asymmetries);
  report->mean_acceleration = PoolMotion(motion).mean_acceleration;
  report->parts = PoolPartRates(parts, frames);
}

}  // namespace

void QualityOptions::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("QualityOptions::" + what); };
  if (!std::isfinite(gate_fraction) || gate_fraction < 0) fail("gate_fraction must be finite and >= 0");
  if (!std::isfinite(gate_min_px) || gate_min_px < 0) fail("gate_min_px must be finite and >= 0");
  if (!std::isfinite(min_candidate_score)) fail("min_candidate_score must be finite");
  if (min_track_frames < 1) fail("min_track_frames must be >= 1");
}

double ErrorStats::match_rate() const { return Ratio(matched, projected); }
double QualityReport::person_fraction() const { return Ratio(frames_with_person, frames); }
double QualityReport::main_id_fraction() const { return Ratio(main_id_frames, frames); }

const TrackReport* QualityReport::MainTrack() const {
  for (const TrackReport& t : people)
    if (t.id == main_id) return &t;
  return nullptr;
}

QualityReport ComputeQualityReport(const QualityInputs& inputs, const QualityOptions& options) {
  options.Validate();
  for (std::size_t f = 0; f < inputs.frames.size(); ++f) CheckFrame(inputs, f);
  QualityReport report;
  report.layout = inputs.layout.name;
  report.joint_names = inputs.layout.joint_names;
  for (const Camera& camera : inputs.cameras) report.camera_names.push_back(camera.name());
  report.fps = inputs.fps;
  report.options = options;
  report.frames = inputs.frames.size();
  if (!inputs.frames.empty()) {
    report.first_frame = inputs.frames.front().frame_id;
    report.last_frame = inputs.frames.back().frame_id;
  }
  for (const QualityFrame& frame : inputs.frames) report.frames_with_person += frame.people.empty() ? 0 : 1;
  report.reprojection = ComputeReprojection(inputs, options);
  for (const TrackSamples& track : CollectTracks(inputs)) report.people.push_back(MeasureTrack(inputs, track));
  report.parts_recorded = inputs.parts_recorded;
  Pool(&report);
  return report;
}

}  // namespace tcap::quality
