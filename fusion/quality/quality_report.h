#pragma once
/// @file A quality report of a capture run that needs no ground truth: how well the 3D
/// people reproject onto the 2D detections, how rigid their bones stay, how much their
/// joints shake, how steady their track ids are and how often their hands and face were
/// observed. The inputs (QualityInputs) are what a recording holds; each figure is
/// described where it is declared below.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap::quality {

/// Settings of ComputeQualityReport.
struct QualityOptions {
  /// A projected joint is matched to a 2D candidate only within this fraction of the
  /// person's projected size in that view (the diagonal of the box around its projected
  /// joints), so the gate scales with distance and image resolution. 0.1 lets through any
  /// plausible detector error (a few % of the body) but not a neighbouring joint.
  double gate_fraction = 0.1;
  /// The gate never shrinks below this (px), so a far, small person still matches.
  double gate_min_px = 10.0;
  /// Candidates scoring at or below this are not detections (0: every candidate counts).
  double min_candidate_score = 0.0;
  /// Tracks shorter than this (frames) are listed but left out of the run's pooled bone,
  /// symmetry and jitter figures: a few-frame ghost says nothing about rigidity.
  int min_track_frames = 10;

  /// @throws std::invalid_argument naming the field: gate_fraction or gate_min_px
  /// negative or not finite, min_candidate_score not finite, min_track_frames < 1.
  void Validate() const;
};

/// One frame of a run as the report needs it.
struct QualityFrame {
  std::int64_t frame_id = 0;
  /// The 3D people fusion estimated for the frame (empty: nobody, or no skeletons sample).
  std::vector<Skeleton3D> people;
  /// The 2D detections, one entry per camera (empty: none recorded for the frame).
  FrameDetections views;
  /// The hand and face observations of every view (each names its view and person).
  std::vector<PartObservation> parts;
};

/// Everything ComputeQualityReport reads.
struct QualityInputs {
  std::vector<Camera> cameras;      ///< the rig, in view order
  SkeletonLayout layout;            ///< layout of the skeletons and detections
  std::vector<QualityFrame> frames; ///< every frame of the run, increasing frame_id
  /// Whether the run recorded hand/face observations at all; without them the part rates
  /// are unknown (NaN), not 0.
  bool parts_recorded = false;
  /// Frame rate (Hz); 0 when unknown: speeds and accelerations are then NaN.
  double fps = 0.0;
};

/// Reprojection errors of one set of projected joints.
struct ErrorStats {
  std::size_t projected = 0;  ///< estimated joints projecting inside the image
  std::size_t matched = 0;    ///< of those, the ones with a detection within the gate
  double median_px = 0.0;     ///< median error of the matched ones (NaN when none)
  double p90_px = 0.0;        ///< 90th percentile of the same (NaN when none)
  /// matched / projected (NaN when nothing projected): how much of the 3D result the
  /// detector confirms; errors beyond the gate show here, not in the medians.
  double match_rate() const;
};

/// The reprojection errors of one camera.
struct CameraReprojection {
  std::string camera;               ///< the camera's name
  ErrorStats all;                   ///< every joint
  std::vector<ErrorStats> joints;   ///< per layout joint
};

/// Reprojection error of the 3D people against the 2D detections. For every frame,
/// person, joint with confidence > 0 and view where it projects (Camera::Project, lens
/// distortion included) into the image, the nearest candidate of that joint in that view
/// within the gate (QualityOptions) is taken as the person's detection. Two close people
/// cannot share a candidate: per view and joint, the (person, candidate) pairs inside the
/// gates are assigned greedily in increasing distance, so each candidate goes to the
/// person projecting nearest to it.
///
/// Why this is a fair measure without ground truth: the detections are the independent
/// evidence the 3D result was fitted to, and the nearest candidate is the one a correct
/// association would have used. Its bias: taking the nearest of several candidates and
/// dropping everything beyond the gate can only shorten errors, so the medians are
/// optimistic for cluttered views and gross errors appear as a lower match rate instead.
/// It also measures consistency with the detector, not truth: a detector bias shared by
/// all views (e.g. a hip keypoint placed too high) is invisible.
struct ReprojectionReport {
  ErrorStats all;                            ///< every camera and joint
  std::vector<CameraReprojection> cameras;   ///< in rig order
  std::vector<ErrorStats> joints;            ///< per layout joint, all cameras
};

/// Lengths of one bone of one person over the frames both its joints were estimated.
struct BoneStats {
  std::string name;         ///< "<parent>-<child>", layout joint names
  int parent = -1, child = -1;
  std::size_t samples = 0;  ///< frames measured
  double mean_m = 0.0;      ///< mean length (m)
  double std_m = 0.0;       ///< population standard deviation (m)
  /// Coefficient of variation std / mean: 0 for a rigid bone; NaN when unmeasured.
  double cv = 0.0;
  /// Whether a joint of the bone is a face keypoint (named Nose, *Eye or *Ear): a few
  /// centimetres long, so detector noise gives it a large CV that says little about the
  /// body.
  bool face = false;
};

/// Left/right asymmetry of one mirrored bone pair: the median over the frames where both
/// were measured of |L - R| / ((L + R) / 2).
struct SymmetryStats {
  std::string left, right;  ///< the two BoneStats names
  std::size_t samples = 0;  ///< frames with both measured
  double asymmetry = 0.0;   ///< NaN when never both measured
};

/// Motion of one joint of one person, from finite differences over consecutive frames in
/// which the person exists and the joint is estimated.
struct JointMotion {
  std::size_t samples = 0;         ///< second differences taken
  /// Mean |x(f+1) - 2 x(f) + x(f-1)| * fps^2 (m/s^2): tracker jitter shows as large
  /// accelerations at small speeds. NaN when unknown (no samples, no fps).
  double mean_acceleration = 0.0;
  double mean_speed = 0.0;         ///< mean |x(f+1) - x(f)| * fps (m/s), for context
};

/// How often one body part of one person was observed.
struct PartRate {
  double rate = 0.0;        ///< fraction of the person's frames with >= 1 observation in any view
  double mean_views = 0.0;  ///< views observing it, averaged over the person's frames
};

/// Index of PartRate arrays: BodyPart values (left hand, right hand, face).
inline constexpr int kPartKinds = 3;

/// Everything measured about one track id.
struct TrackReport {
  int id = -1;
  std::size_t frames = 0;                 ///< frames the id exists in
  std::int64_t first = 0, last = 0;       ///< first and last of those frame ids
  /// Maximal runs of consecutive frame ids, [first, last] inclusive; more than one
  /// means the track was lost and picked up again under the same id.
  std::vector<std::pair<std::int64_t, std::int64_t>> runs;
  std::vector<BoneStats> bones;           ///< one per non-root layout joint
  double median_bone_cv = 0.0;            ///< median over measured bones (NaN when none)
  double median_body_bone_cv = 0.0;       ///< the same without face bones (BoneStats::face)
  std::vector<SymmetryStats> symmetry;    ///< one per mirrored bone pair
  double median_asymmetry = 0.0;          ///< median over measured pairs (NaN when none)
  std::vector<JointMotion> joints;        ///< per layout joint
  double mean_acceleration = 0.0;         ///< over all joints' samples (m/s^2; NaN when none)
  double mean_speed = 0.0;                ///< over all joints' samples (m/s; NaN when none)
  std::array<PartRate, kPartKinds> parts{};  ///< NaN when the run recorded no parts
};

/// The whole report.
struct QualityReport {
  std::string layout;                     ///< layout name
  std::vector<std::string> joint_names;   ///< layout joint names
  std::vector<std::string> camera_names;  ///< rig order
  double fps = 0.0;                       ///< as given (0: unknown)
  QualityOptions options;                 ///< the settings used
  std::size_t frames = 0;                 ///< frames in the run
  std::int64_t first_frame = 0, last_frame = 0;
  std::size_t frames_with_person = 0;     ///< frames with >= 1 person
  int main_id = -1;                       ///< the id present in the most frames (-1: nobody)
  std::size_t main_id_frames = 0;         ///< frames the main id is present in
  ReprojectionReport reprojection;
  std::vector<TrackReport> people;        ///< by increasing id
  /// Pooled over the tracks with >= options.min_track_frames frames: the median of all
  /// their bones' CVs (and of their non-face bones' CVs), the median of all their pairs'
  /// asymmetries, the mean acceleration of all their joint samples (NaN when there are none).
  double median_bone_cv = 0.0, median_body_bone_cv = 0.0, median_asymmetry = 0.0, mean_acceleration = 0.0;
  bool parts_recorded = false;
  /// Pooled over every person-frame (NaN when the run recorded no parts).
  std::array<PartRate, kPartKinds> parts{};

  /// frames_with_person / frames (NaN for an empty run).
  double person_fraction() const;
  /// main_id_frames / frames (NaN for an empty run).
  double main_id_fraction() const;
  /// The main id's entry of `people`, or nullptr when nobody was tracked.
  const TrackReport* MainTrack() const;
};

/// Computes the report. Frames must increase strictly by frame_id; a frame's `views`
/// must be empty or hold one entry per camera shaped for the layout; skeletons must have
/// one column per layout joint and unique ids within a frame.
/// @throws std::invalid_argument naming the frame for inputs breaking these rules, and as
/// QualityOptions::Validate.
QualityReport ComputeQualityReport(const QualityInputs& inputs, const QualityOptions& options = {});

}  // namespace tcap::quality
