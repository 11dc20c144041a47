#include "synthetic/part_detectors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/geometry/rotation.h"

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

PartInView ObservePart(const Camera& camera, const LabelImage& image, const PartTruth& truth, BodyPart part,
                       const PartDetectorErrorModel& errors) {
  PartInView out;
  out.person = truth.label;
  out.part = part;
  const bool face = part == BodyPart::kFace;
  const bool left = part == BodyPart::kLeftHand;
  out.world = face ? *truth.face : *truth.hand[left ? 0 : 1];
  out.regression_bias[0] = truth.regression_bias[0];
  out.regression_bias[1] = truth.regression_bias[1];
  if (!face) {
    const int first = left ? smplx::kLeftHandFirstJoint : smplx::kRightHandFirstJoint;
    out.pose = truth.params->Joints(first, 15);
    out.camera_from_part = camera.R() * truth.posed->rotations[left ? smplx::kLeftWrist : smplx::kRightWrist];
  } else {
    out.camera_from_part = camera.R() * truth.posed->rotations[smplx::kHead];
  }
  if (!PaddedBox(camera, out.world, errors.box_padding, &out.box, &out.pixels, &out.projected)) {
    out.visible.assign(out.world.cols(), false);
    return out;
  }
  out.visible.assign(out.world.cols(), false);
  for (int k = 0; k < out.world.cols(); ++k) {
    out.visible[k] = out.projected[k] && PointVisible(image, camera, out.world.col(k), truth.label, errors.depth_tolerance_m);
    out.visible_count += out.visible[k];
  }
  if (face) {
    const Eigen::Vector3d head = truth.posed->joints.col(smplx::kHead);
    const Eigen::Vector3d forward = truth.posed->rotations[smplx::kHead] * Eigen::Vector3d::UnitZ();
    const bool facing = forward.dot((camera.center() - head).normalized()) >= std::cos(errors.face_max_angle_deg * kPi / 180);
    out.detectable = facing && out.visible_count >= errors.min_visible_face_landmarks &&
                     std::min(out.box.width, out.box.height) >= errors.min_face_box_px;
  } else {
    out.detectable = out.visible_count >= errors.min_visible_hand_keypoints && out.box.Diagonal() >= errors.min_hand_box_px;
  }
  return out;
}

Eigen::Matrix3Xd SimulatePartKeypoints(const PartInView& part, const PixelBox& crop, const PartDetectorErrorModel& errors,
                                       SyntheticRng& rng) {
  const bool face = part.part == BodyPart::kFace;
  const double diag = part.box.Diagonal();
  double sigma = face ? errors.face_pixel_noise + errors.face_relative_noise * diag
                      : errors.hand_pixel_noise + errors.hand_relative_noise * diag;
  if (!face && diag < 30.0) sigma *= 2.0;
  Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Zero(3, part.world.cols());
  for (int k = 0; k < part.world.cols(); ++k) {
    if (!part.projected[k]) continue;
    const Eigen::Vector2d p = part.pixels.col(k);
    if (p.x() < crop.x || p.y() < crop.y || p.x() > crop.x + crop.width || p.y() > crop.y + crop.height) continue;
    const Eigen::Vector2d noise(rng.Gaussian(), rng.Gaussian());
    if (part.visible[k]) {
      out.col(k) << p + sigma * noise, face ? rng.Uniform(0.6, 0.95) : rng.Uniform(0.55, 0.95);
    } else if (face) {
      out.col(k) << p + 4 * sigma * noise, rng.Uniform(0.05, 0.3);
    } else if (!rng.Bernoulli(errors.occluded_miss_rate)) {
      out.col(k) << p + errors.occluded_noise_factor * sigma * noise, rng.Uniform(0.1, 0.35);
    }
  }
  return out;
}

HandRegression SimulateHandRegression(const PartInView& hand, BodyPart regressor_side,
                                      const PartDetectorErrorModel& errors, SyntheticRng& rng) {
  const bool regressor_left = regressor_side == BodyPart::kLeftHand;
  // Fed the other hand, it reads the crop as its own side: thumb on the wrong side.
  Eigen::Matrix<double, 45, 1> pose = regressor_side == hand.part ? hand.pose : MirrorHandPose(hand.pose);
  for (int i = 0; i < 45; ++i) pose(i) += errors.regression_noise_rad * rng.Gaussian();
  if (hand.regression_bias[regressor_left ? 0 : 1]) pose += *hand.regression_bias[regressor_left ? 0 : 1];
  HandRegression out;
  out.pose = pose;
  out.orientation = MatrixToAxisAngle(RandomRotation(rng, errors.regression_orientation_rad) * hand.camera_from_part);
  return out;
}

std::optional<PartObservation> DetectHand(const BodyModel& model, const Camera& camera, int view, const PartInView& hand,
                                          const std::optional<Eigen::Vector2d>& body_wrist,
                                          const PartDetectorErrorModel& errors, SyntheticRng& rng) {
  if (!hand.detectable) return std::nullopt;
  PartObservation out;
  out.view = view;
  out.part = hand.part;
  out.box = hand.box;
  out.keypoints = SimulatePartKeypoints(hand, hand.box, errors, rng);
  const HandRegression regression = SimulateHandRegression(hand, hand.part, errors, rng);
  out.regressed_pose = regression.pose;
  out.regressed_orientation = regression.orientation;
  const Eigen::Vector3d wrist_guess =
      hand.world.col(0) + errors.regression_alignment_m * Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
  ScoreHandObservation(model, camera, wrist_guess, body_wrist, &out);
  return out;
}

std::optional<PartObservation> DetectFace(int view, const PartInView& face, const PartDetectorErrorModel& errors,
                                          SyntheticRng& rng) {
  if (!face.detectable) return std::nullopt;
  PartObservation out;
  out.view = view;
  out.part = BodyPart::kFace;
  out.box = face.box;
  out.keypoints = SimulatePartKeypoints(face, face.box, errors, rng);
  out.zeta = out.xi = 1.0;
  return out;
}

}  // namespace tcap
