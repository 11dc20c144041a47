#pragma once
/// @file A synthetic 2D body detector: turns true 3D skeletons into per-view joint
/// candidates and PAF matrices with an explicit error model.
///
/// Error model, per view, in this order:
///  1. Visibility. A person's joint is visible when it projects (depth > 1 mm) inside
///     the image. Invisible joints never produce a candidate.
///  2. Left/right flips. With probability `left_right_flip_rate` per person and view the
///     detector swaps every left/right joint pair of that person (names "L..."/"R..."),
///     as detectors do for people seen from behind. The PAFs stay self-consistent.
///  3. Occlusion by depth order. A joint is occluded when a body part of another person
///     covers it in the image and is nearer the camera there by more than
///     `occlusion_depth_margin` (m). Body parts are the layout's kinematic bones as
///     segments of radius `occlusion_radius_px`, plus, when the layout names shoulders
///     and hips, the torso sides and the filled torso quadrilateral. Depth along a part
///     is interpolated linearly in the image (along the segment, or barycentrically over
///     the torso). An occluded joint is missed with probability `occlusion_miss_rate`.
///  4. Misses. Any remaining visible joint is missed with probability `miss_rate`.
///  5. True candidates: the projected pixel plus isotropic Gaussian noise of
///     `pixel_noise_sigma` pixels per axis (clamped into the image), score ~ U(0.5, 0.95).
///  6. False positives: Poisson(`false_positive_rate`) extra candidates per joint type and
///     view, uniform over the image, score ~ U(0.15, 0.5).
///  7. Candidate order is shuffled per joint.
///  8. PAFs, for limb (A, B) of the layout, entry (a, b):
///     - U(0.6, 0.95) when a and b come from the same person;
///     - U(0.3, 0.7) when they come from different people p, q whose joints A, or whose
///       joints B, project closer than `paf_confusion_distance_px` (the limb fields of
///       close people overlap, so the network links across them);
///     - U(0.6, 0.95) as well, with probability `hidden_limb_takeover_rate`, from a's
///       person's joint A to another person's candidate b when a's person's own joint B
///       was hidden (missed by occlusion, step 3) and the other's B projects closer than
///       `paf_confusion_distance_px` to where it would be (and likewise from the B side):
///       the network continues a limb it cannot see onto the nearest matching joint, as
///       OpenPose does in close interaction (Shelf: a wrist behind somebody linked, as
///       strongly as a real forearm, to another person's wrist 100 px away);
///     - 0 otherwise, including every entry that involves a false positive.
///     These ranges match OpenPose PAF scores after the 4D-association x^0.2 transform.
/// Random draws come from one deterministic stream per view derived from `seed`.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// Parameters of the synthetic detector's error model (see the file comment).
struct DetectorErrorModel {
  double pixel_noise_sigma = 3.0;          ///< px, Gaussian noise per axis on true candidates
  double miss_rate = 0.05;                 ///< probability that a visible, unoccluded joint is missed
  double false_positive_rate = 0.02;       ///< expected spurious candidates per joint type per view
  double paf_confusion_distance_px = 40.0; ///< px; closer joints of two people let PAFs leak across them
  double occlusion_radius_px = 15.0;       ///< px; a nearer segment this close hides a joint
  double occlusion_depth_margin = 0.1;     ///< m; the segment must be this much nearer to occlude
  double occlusion_miss_rate = 0.8;        ///< probability that an occluded joint is missed
  double left_right_flip_rate = 0.0;       ///< probability per person and view of a whole-body L/R swap
  /// Probability that a limb whose end was hidden by occlusion is continued, with a real
  /// limb's PAF, onto another person's joint nearby (PAF rules in the file comment).
  double hidden_limb_takeover_rate = 0.0;

  /// @throws std::invalid_argument naming the first out-of-range field.
  void Validate() const;
};

/// Detections of one frame together with their ground-truth labels.
struct LabelledDetections {
  FrameDetections detections;
  /// owner[view][joint][candidate]: index into `people` of the person whose joint made
  /// the candidate (after a left/right flip: the person, not the true joint side), or -1
  /// for a false positive.
  std::vector<std::vector<std::vector<int>>> owner;
};

/// Simulates the detector on every camera. `people[p]` holds person p's joints (3 x J,
/// world metres) in `layout` order. Deterministic given `seed`.
/// @throws std::invalid_argument when a skeleton does not match the layout or the model is invalid.
LabelledDetections SimulateDetections(const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                                      const std::vector<Eigen::Matrix3Xd>& people, const DetectorErrorModel& model,
                                      uint64_t seed);

/// The detections of camera `camera` alone, exactly as SimulateDetections makes them for
/// that view (each view has its own random stream), with the candidates' owners in
/// `owner` when given. For a node that simulates one camera of a large rig.
/// @throws std::invalid_argument as SimulateDetections, or for a camera outside `cameras`.
ViewDetections SimulateViewDetections(const std::vector<Camera>& cameras, int camera, const SkeletonLayout& layout,
                                      const std::vector<Eigen::Matrix3Xd>& people, const DetectorErrorModel& model,
                                      uint64_t seed, std::vector<std::vector<int>>* owner = nullptr);

}  // namespace tcap
