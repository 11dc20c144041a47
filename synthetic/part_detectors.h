#pragma once
/// @file Synthetic hand and face detectors for the total-capture world, each with an
/// explicit error model. They see the true model keypoints of one person in one view,
/// plus a rendered label/depth image of everybody for occlusion.
///
/// Hand keypoint detector (the detection modality; chirality invariant):
///  - a keypoint is visible when PointVisible() holds (in the image, not behind someone
///    else's surface, not more than `depth_tolerance_m` behind the person's own surface);
///  - the hand is detected when at least `min_visible_hand_keypoints` are visible and its
///    box diagonal is at least `min_hand_box_px`; the box is the true keypoints' bounding
///    box padded by `box_padding` on each side and clipped to the image;
///  - visible keypoints: Gaussian noise of sigma = hand_pixel_noise + hand_relative_noise x
///    diag (twice that below 30 px diag: small hands are blurry), confidence U(0.55, 0.95);
///  - occluded keypoints: missed (confidence 0) with probability occluded_miss_rate,
///    otherwise a guess with occluded_noise_factor times the noise and confidence U(0.1, 0.35).
/// Hand pose regressor (the regression modality; chirality specific):
///  - fed the hand it was built for: the true 45 hand parameters plus a per-person, per-hand
///    bias (sigma regression_bias_rad, fixed for the sequence) plus per-view noise
///    (regression_noise_rad); the hand's global orientation in the camera frame with a
///    random rotation of regression_orientation_rad; no pixel alignment: its 2D keypoints
///    come from a mean-shape hand placed at the wrist with regression_alignment_m of error;
///  - fed the other hand: it reads the crop as its own side: the mirrored finger pose, in
///    the crop's orientation, on its own hand model, which puts the thumb on the wrong side.
/// Face landmark detector (68 iBUG points):
///  - the face is seen when its forward direction is within face_max_angle_deg of the
///    direction to the camera and at least min_visible_face_landmarks are visible;
///  - visible landmarks: noise of face_pixel_noise + face_relative_noise x diag, confidence
///    U(0.6, 0.95); occluded: 4x the noise, confidence U(0.05, 0.3).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "edge/bootstrap/part_scores.h"
#include "edge/bootstrap/regressed_hand.h"
#include "common/render/label_renderer.h"
#include "synthetic/hand_shapes.h"
#include "synthetic/random.h"

namespace tcap {

/// Parameters of the synthetic part detectors (see the file comment).
struct PartDetectorErrorModel {
  double depth_tolerance_m = 0.03;
  double box_padding = 0.15;
  double hand_pixel_noise = 1.0;      ///< px
  double hand_relative_noise = 0.025; ///< x box diagonal
  double occluded_miss_rate = 0.5;
  double occluded_noise_factor = 3.0;
  int min_visible_hand_keypoints = 6;
  double min_hand_box_px = 10.0;
  double regression_bias_rad = 0.12;
  double regression_noise_rad = 0.05;
  double regression_orientation_rad = 0.12;
  double regression_alignment_m = 0.01;
  double face_pixel_noise = 0.8;      ///< px
  double face_relative_noise = 0.012; ///< x box diagonal
  double face_max_angle_deg = 75.0;
  int min_visible_face_landmarks = 20;
  double min_face_box_px = 12.0;

  /// @throws std::invalid_argument naming the first out-of-range field.
  void Validate() const;
};

/// One person's truth in one frame, as the part detectors need it.
struct PartTruth {
  int label = 0;                      ///< the person's label in the rendered image
  const BodyModelParams* params = nullptr;
  const PosedBody* posed = nullptr;   ///< joints and rotations (mesh not needed)
  const Eigen::Matrix3Xd* hand[2] = {nullptr, nullptr};  ///< 3 x 21 true keypoints, left then right
  const Eigen::Matrix3Xd* face = nullptr;                 ///< 3 x 68
  /// Per regressor (left, right): its fixed bias for this person (45 values).
  const Eigen::Matrix<double, 45, 1>* regression_bias[2] = {nullptr, nullptr};
};

/// A hand or a face as one view sees it: where its keypoints project and which are visible.
struct PartInView {
  int person = -1;
  BodyPart part = BodyPart::kLeftHand;
  Eigen::Matrix3Xd world;        ///< 3 x N true keypoints (m)
  Eigen::Matrix2Xd pixels;       ///< their projections (valid where `projected`)
  std::vector<bool> projected, visible;
  int visible_count = 0;
  PixelBox box;                  ///< padded bounding box of the projections, clipped to the image
  bool detectable = false;       ///< passes the detector's visibility, size (and, faces, facing) thresholds
  Eigen::Matrix<double, 45, 1> pose = Eigen::Matrix<double, 45, 1>::Zero();  ///< hands: the true hand pose
  Eigen::Matrix3d camera_from_part = Eigen::Matrix3d::Identity();  ///< hands: the wrist frame in the camera
  const Eigen::Matrix<double, 45, 1>* regression_bias[2] = {nullptr, nullptr};  ///< copied from PartTruth
};

/// How `camera` sees `part` of `truth`, with occlusion from `image` (everybody rendered).
PartInView ObservePart(const Camera& camera, const LabelImage& image, const PartTruth& truth, BodyPart part,
                       const PartDetectorErrorModel& errors);

/// The keypoint detector run on a crop `crop` showing `part`: 3 x N (pixel x, y, confidence),
/// with the file comment's noise model (noise scaled by the part's box); keypoints outside
/// the crop are not seen (confidence 0).
Eigen::Matrix3Xd SimulatePartKeypoints(const PartInView& part, const PixelBox& crop, const PartDetectorErrorModel& errors,
                                       SyntheticRng& rng);

/// The regressor built for `regressor_side` run on a crop of `hand` (see the file comment).
HandRegression SimulateHandRegression(const PartInView& hand, BodyPart regressor_side,
                                      const PartDetectorErrorModel& errors, SyntheticRng& rng);

/// The detector-level observation of a hand that is known to be `side` of its person (the
/// world's oracle: the right person and side, the hand's own box as RoI); nullopt when not
/// detectable. zeta from the regression placed at the true wrist (with
/// regression_alignment_m of error), xi from `body_wrist` (0 without it). person_id is the
/// caller's.
std::optional<PartObservation> DetectHand(const BodyModel& model, const Camera& camera, int view, const PartInView& hand,
                                          const std::optional<Eigen::Vector2d>& body_wrist,
                                          const PartDetectorErrorModel& errors, SyntheticRng& rng);

/// The face counterpart; zeta and xi are 1 (faces have one modality).
std::optional<PartObservation> DetectFace(int view, const PartInView& face, const PartDetectorErrorModel& errors,
                                          SyntheticRng& rng);

}  // namespace tcap
