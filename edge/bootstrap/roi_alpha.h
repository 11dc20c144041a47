#pragma once
/// @file RoI_alpha (Zhang et al., ICCV 2021, Eq. 1): the region of a hand or a head in one
/// view, from the person's 3D skeleton: a sphere of radius R around the 3D centre O,
/// projected: centre o = P_c(O), radius r = f_c R / d_c(O).

#include <Eigen/Core>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "edge/bootstrap/bootstrap_options.h"

namespace tcap {

/// One person as an edge sees it: the 3D skeleton of the frame (BODY_25, 4 x 25 with
/// confidence) and the body detections of this view it was associated with (3 x 25:
/// pixel x, y, score; score 0 where not associated here).
struct PersonInView {
  int id = -1;
  Eigen::Matrix4Xd joints;
  Eigen::Matrix3Xd associated;
};

/// One RoI_alpha.
struct RoiAlpha {
  int person_id = -1;
  BodyPart part = BodyPart::kLeftHand;
  Eigen::Vector3d centre_world = Eigen::Vector3d::Zero();  ///< O (m)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();        ///< o (px)
  double radius = 0.0;                                     ///< r (px)
  PixelBox box;                      ///< the square around the circle, clipped to the image
  /// The associated 2D body joint the RoI hangs from: the wrist (hands) or the nose (faces).
  Eigen::Vector2d body_anchor = Eigen::Vector2d::Zero();
  Eigen::Vector3d wrist_world = Eigen::Vector3d::Zero();  ///< hands: the 3D wrist
};

/// The RoI_alpha of every hand and head of `people` in `camera`'s view. A hand gets one
/// only where its wrist (and elbow) are known in 3D and the wrist was associated to a 2D
/// detection in this view; a head where a head joint (nose, eyes, ears) was. RoIs behind
/// the camera, off the image or smaller than options.min_roi_px are skipped.
/// @throws std::invalid_argument for skeletons that are not BODY_25.
std::vector<RoiAlpha> ComputeRoiAlpha(const Camera& camera, const std::vector<PersonInView>& people,
                                      const BootstrapOptions& options);

}  // namespace tcap
