#pragma once
/// @file What an edge reports about one hand or face of one person in one view: the
/// retained RoI, its 2D keypoints, the hand pose regression and the scores that weight it
/// in fitting (Zhang et al., ICCV 2021, Sections 4 and 5). Crops never leave the edge;
/// only these observations do.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "common/geometry/pixel_box.h"

namespace tcap {

/// The parts bootstrapped on the edge.
enum class BodyPart { kLeftHand = 0, kRightHand = 1, kFace = 2 };

/// "left_hand", "right_hand" or "face".
std::string_view BodyPartName(BodyPart part);
/// Keypoints a part's detector gives: 21 per hand (OpenPose hand order), 68 per face (iBUG).
int BodyPartKeypointCount(BodyPart part);

/// What a hand pose regressor returns for one crop: the 45 hand parameters (SMPL-X hand
/// joint order, absolute) and the hand's global orientation (axis-angle, camera frame).
struct HandRegression {
  Eigen::Matrix<double, 45, 1> pose = Eigen::Matrix<double, 45, 1>::Zero();
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();
};

/// One retained part proposal.
struct PartObservation {
  int view = -1;       ///< camera index in the rig
  int person_id = -1;  ///< tracked person the part belongs to
  BodyPart part = BodyPart::kLeftHand;
  PixelBox box;        ///< RoI_beta (hands) or the face box
  /// 3 x N: pixel x, pixel y, confidence in [0, 1] (0 = not detected), N = BodyPartKeypointCount(part).
  Eigen::Matrix3Xd keypoints;
  /// Hands: the regressed hand pose, 45 values (15 joints x axis-angle, SMPL-X hand joint
  /// order, absolute: flat hand = 0). Empty for faces or when no regressor ran.
  Eigen::VectorXd regressed_pose;
  /// Hands: the regressed global orientation of the hand (axis-angle, camera frame of
  /// `view`), meaningful when `regressed_pose` is set.
  Eigen::Vector3d regressed_orientation = Eigen::Vector3d::Zero();
  double zeta = 0.0;  ///< cross-modality score, Eq. 2, in [0, 1]
  double xi = 0.0;    ///< cross-scale score, Eq. 3, in [0, 1]
};

}  // namespace tcap
