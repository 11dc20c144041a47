#pragma once
/// @file Hand and head regions of a person from the 2D body alone (COCO-17), for a single
/// image where no 3D skeleton exists: the image counterpart of RoI_alpha (Zhang et al.,
/// ICCV 2021, Eq. 1; roi_alpha.h), with the person's metric scale read off the image.
///
/// Scale: pixels per metre = the largest of (segment length in px / its typical length in
/// m) over the confident segments torso (mid-shoulder to mid-hip, 0.50 m), shoulders
/// (0.36 m), ears (0.15 m) and eyes (0.065 m). Foreshortening only shortens a segment, so
/// the longest estimate is the least foreshortened one; the face segments keep close-ups
/// (no torso in view) usable. A RoI is then the square of side 2 R pixels-per-metre, R the
/// paper's sphere radius, so RoIs grow with the person as Eq. 1's r = f R / d does.
///
/// Hand centre: beyond the wrist along the forearm by `hand_extrapolation` forearms (as
/// roi_alpha.h does in 3D), the wrist itself where the elbow is not confident. Head centre:
/// the mean of the confident nose, eyes and ears.

#include <Eigen/Core>
#include <optional>

#include "common/parts/part_observation.h"
#include "edge/bootstrap/bootstrap_options.h"

namespace tcap {

/// How RoIs are cut from a 2D body. Defaults are BootstrapOptions' (the paper's R).
struct PersonRoiOptions {
  double hand_radius_m = BootstrapOptions{}.hand_radius_m;
  double head_radius_m = BootstrapOptions{}.face_radius_m;
  double hand_extrapolation = BootstrapOptions{}.hand_extrapolation;
  double min_keypoint_score = 0.2;  ///< keypoints below are not used
  double min_roi_px = 24.0;         ///< RoIs are at least this wide: the networks need some pixels
  /// @throws std::invalid_argument naming the first invalid field.
  void Validate() const;
};

/// Pixels per metre of a COCO-17 person (3 x 17: x, y, score; see the file comment), or
/// nullopt when no scale segment is confident.
std::optional<double> PixelsPerMetre(const Eigen::Matrix3Xd& coco17, double min_score);

/// The hand RoI of the person's `left` or right wrist, or nullopt when the wrist (or the
/// scale) is not confident. `anchor`, when given, receives the wrist.
std::optional<PixelBox> HandRoiOf(const Eigen::Matrix3Xd& coco17, bool left, const PersonRoiOptions& options,
                                  Eigen::Vector2d* anchor = nullptr);

/// The head RoI of the person, or nullopt when no head keypoint (or the scale) is confident.
std::optional<PixelBox> HeadRoiOf(const Eigen::Matrix3Xd& coco17, const PersonRoiOptions& options);

}  // namespace tcap
