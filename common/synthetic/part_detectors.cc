#include "common/synthetic/part_detectors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tcap {
namespace {

constexpr double kPi = 3.14159265358979323846;

void Require(bool ok, const char* field) {
  if (!ok) throw std::invalid_argument(std::string("PartDetectorErrorModel.") + field + " out of range");
}

Eigen::Matrix3d RandomRotation(SyntheticRng& rng, double sigma) {
  return AxisAngleToMatrix(Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()) * sigma);
}

// Bounding box of the projectable points, padded and clipped to the image; false when none projects.
bool PaddedBox(const Camera& camera, const Eigen::Matrix3Xd& points, double padding, PixelBox* box,
               Eigen::Matrix2Xd* pixels, std::vector<bool>* projected) {
  pixels->resize(2, points.cols());
  projected->assign(points.cols(), false);
  Eigen::Vector2d lo(1e18, 1e18), hi(-1e18, -1e18);
  for (int k = 0; k < points.cols(); ++k) {
    Eigen::Vector2d p;
    if (!camera.Project(points.col(k), &p)) continue;
    pixels->col(k) = p;
    (*projected)[k] = true;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lo.x() > hi.x()) return false;
  const Eigen::Vector2d pad = padding * (hi - lo) + Eigen::Vector2d(2, 2);
  lo = (lo - pad).cwiseMax(Eigen::Vector2d(0, 0));
  hi = (hi + pad).cwiseMin(Eigen::Vector2d(camera.width(), camera.height()));
  if (lo.x() >= hi.x() || lo.y() >= hi.y()) return false;
  *box = {lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y()};
  return true;
}

}  // namespace

void PartDetectorErrorModel::Validate() const {
  Require(depth_tolerance_m >= 0, "depth_tolerance_m");
  Require(box_padding >= 0 && box_padding <= 1, "box_padding");
  Require(hand_pixel_noise >= 0 && hand_relative_noise >= 0, "hand noise");
  Require(occluded_miss_rate >= 0 && occluded_miss_rate <= 1, "occluded_miss_rate");
  Require(occluded_noise_factor >= 1, "occluded_noise_factor");
  Require(min_visible_hand_keypoints >= 1 && min_visible_hand_keypoints <= 21, "min_visible_hand_keypoints");
  Require(min_hand_box_px >= 0 && min_face_box_px >= 0, "min box sizes");
  Require(regression_bias_rad >= 0 && regression_noise_rad >= 0 && regression_orientation_rad >= 0 &&
              regression_alignment_m >= 0,
          "regression errors");
  Require(face_pixel_noise >= 0 && face_relative_noise >= 0, "face noise");
  Require(face_max_angle_deg > 0 && face_max_angle_deg <= 180, "face_max_angle_deg");
  Require(min_visible_face_landmarks >= 1 && min_visible_face_landmarks <= 68, "min_visible_face_landmarks");
}

Eigen::Matrix2Xd ProjectRegressedHand(const BodyModel& model, const Camera& camera, bool left,
                                      const Eigen::Matrix<double, 45, 1>& hand_pose, const Eigen::Vector3d& orientation,
                                      const Eigen::Vector3d& wrist_world) {
  BodyModelParams params;
  params.pose.col(0) = MatrixToAxisAngle(camera.R().transpose() * AxisAngleToMatrix(orientation));
  params.SetJoints(left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint, hand_pose);
  const Eigen::Matrix3Xd hand = model.Points(params, left ? model.keypoints().left_hand : model.keypoints().right_hand);
  Eigen::Matrix2Xd pixels(2, hand.cols());
  for (int k = 0; k < hand.cols(); ++k) {
    Eigen::Vector2d p(-1e6, -1e6);
    camera.Project(wrist_world + hand.col(k) - hand.col(0), &p);
    pixels.col(k) = p;
  }
  return pixels;
}

std::optional<PartObservation> DetectHand(const BodyModel& model, const Camera& camera, int view, const LabelImage& image,
                                          const PartTruth& truth, BodyPart side, BodyPart regressor_side,
                                          const std::optional<Eigen::Vector2d>& body_wrist,
                                          const PartDetectorErrorModel& errors, SyntheticRng& rng) {
  const bool left = side == BodyPart::kLeftHand;
  const Eigen::Matrix3Xd& keypoints = *truth.hand[left ? 0 : 1];
  PartObservation out;
  Eigen::Matrix2Xd pixels;
  std::vector<bool> projected;
  if (!PaddedBox(camera, keypoints, errors.box_padding, &out.box, &pixels, &projected)) return std::nullopt;
  std::vector<bool> visible(keypoints.cols());
  int visible_count = 0;
  for (int k = 0; k < keypoints.cols(); ++k) {
    visible[k] = projected[k] && PointVisible(image, camera, keypoints.col(k), truth.label, errors.depth_tolerance_m);
    visible_count += visible[k];
  }
  const double diag = out.box.Diagonal();
  if (visible_count < errors.min_visible_hand_keypoints || diag < errors.min_hand_box_px) return std::nullopt;

  out.view = view;
  out.part = side;
  double sigma = errors.hand_pixel_noise + errors.hand_relative_noise * diag;
  if (diag < 30.0) sigma *= 2.0;
  out.keypoints = Eigen::Matrix3Xd::Zero(3, keypoints.cols());
  for (int k = 0; k < keypoints.cols(); ++k) {
    if (!projected[k]) continue;
    if (visible[k]) {
      out.keypoints.col(k) << pixels.col(k) + sigma * Eigen::Vector2d(rng.Gaussian(), rng.Gaussian()), rng.Uniform(0.55, 0.95);
    } else if (!rng.Bernoulli(errors.occluded_miss_rate)) {
      out.keypoints.col(k) << pixels.col(k) + errors.occluded_noise_factor * sigma * Eigen::Vector2d(rng.Gaussian(), rng.Gaussian()),
          rng.Uniform(0.1, 0.35);
    }
  }

  // The regression of the crop by a regressor built for `regressor_side`.
  const bool regressor_left = regressor_side == BodyPart::kLeftHand;
  const int first = left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
  const int wrist = left ? smplx::kLeftWrist : smplx::kRightWrist;
  Eigen::Matrix<double, 45, 1> pose = truth.params->Joints(first, 15);
  const Eigen::Matrix3d camera_from_hand = camera.R() * truth.posed->rotations[wrist];
  if (regressor_left != left) pose = MirrorHandPose(pose);  // read as the other hand: thumb on the wrong side
  Eigen::Matrix<double, 45, 1> noise;
  for (int i = 0; i < 45; ++i) noise(i) = errors.regression_noise_rad * rng.Gaussian();
  out.regressed_pose = pose + *truth.regression_bias[regressor_left ? 0 : 1] + noise;
  out.regressed_orientation = MatrixToAxisAngle(RandomRotation(rng, errors.regression_orientation_rad) * camera_from_hand);
  const Eigen::Vector3d wrist_guess =
      keypoints.col(0) + errors.regression_alignment_m * Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
  const Eigen::Matrix2Xd regressed = ProjectRegressedHand(model, camera, regressor_left, out.regressed_pose,
                                                          out.regressed_orientation, wrist_guess);
  out.zeta = CrossModalityScore(regressed, out.keypoints, diag);
  out.xi = body_wrist && out.keypoints(2, 0) > 0 ? CrossScaleScore(*body_wrist, out.keypoints.col(0).head<2>(), diag) : 0.0;
  return out;
}

std::optional<PartObservation> DetectFace(const Camera& camera, int view, const LabelImage& image,
                                          const PartTruth& truth, const PartDetectorErrorModel& errors,
                                          SyntheticRng& rng) {
  const Eigen::Vector3d head = truth.posed->joints.col(smplx::kHead);
  const Eigen::Vector3d forward = truth.posed->rotations[smplx::kHead] * Eigen::Vector3d::UnitZ();
  if (forward.dot((camera.center() - head).normalized()) < std::cos(errors.face_max_angle_deg * kPi / 180)) {
    return std::nullopt;
  }
  const Eigen::Matrix3Xd& landmarks = *truth.face;
  PartObservation out;
  Eigen::Matrix2Xd pixels;
  std::vector<bool> projected;
  if (!PaddedBox(camera, landmarks, errors.box_padding, &out.box, &pixels, &projected)) return std::nullopt;
  if (std::min(out.box.width, out.box.height) < errors.min_face_box_px) return std::nullopt;
  std::vector<bool> visible(landmarks.cols());
  int visible_count = 0;
  for (int k = 0; k < landmarks.cols(); ++k) {
    visible[k] = projected[k] && PointVisible(image, camera, landmarks.col(k), truth.label, errors.depth_tolerance_m);
    visible_count += visible[k];
  }
  if (visible_count < errors.min_visible_face_landmarks) return std::nullopt;
  out.view = view;
  out.part = BodyPart::kFace;
  const double sigma = errors.face_pixel_noise + errors.face_relative_noise * out.box.Diagonal();
  out.keypoints = Eigen::Matrix3Xd::Zero(3, landmarks.cols());
  for (int k = 0; k < landmarks.cols(); ++k) {
    if (!projected[k]) continue;
    const double s = visible[k] ? sigma : 4 * sigma;
    out.keypoints.col(k) << pixels.col(k) + s * Eigen::Vector2d(rng.Gaussian(), rng.Gaussian()),
        visible[k] ? rng.Uniform(0.6, 0.95) : rng.Uniform(0.05, 0.3);
  }
  out.zeta = out.xi = 1.0;
  return out;
}

}  // namespace tcap
