#pragma once
/// @file BODY_25 predictions -> the SHELF15 ground-truth layout (FORMAT.md 5 and 7), with two
/// head models: the reference evaluator's formula and a calibrated head-frame model.

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "common/skeleton/detections.h"

namespace tcap {

/// 15 SHELF15 joints as columns (x, y, z in world metres), in the GT order of FORMAT.md 5:
/// 0 RAnkle .. 11 LWrist, 12 bottom of head, 13 top of head, 14 pelvis.
using Shelf15Pose = Eigen::Matrix<double, 3, 15>;

/// How SHELF15 joints 12 (bottom of head) and 13 (top of head) are synthesised, since
/// BODY_25 has no such joints.
enum class HeadModelKind {
  /// Exactly the reference evaluator (FORMAT.md 7): bottom = midpoint of the shoulder centre
  /// and the ear centre; top = bottom + 0.125 m * faceDir + 0.145 m * world z.
  kReference,
  /// A head coordinate frame from the head joints, with coefficients from HeadModel.
  kHeadFrame,
};

/// "reference" or "frame".
const char* HeadModelKindName(HeadModelKind kind);
/// Parses "reference" / "frame" (case-sensitive); nullopt otherwise.
std::optional<HeadModelKind> ParseHeadModelKind(std::string_view name);

/// Coefficients of the kHeadFrame model. With the head frame (origin, up, forward) of
/// ComputeHeadFrame:
///   bottom of head (Shelf 12) = origin + bottom_up * up + bottom_forward * forward,
///   top of head    (Shelf 13) = origin + top_up * up + top_forward * forward     (metres).
/// `up_blend` weighs the head's own up axis against the torso up axis (1 = head only,
/// 0 = torso only). The coefficients encode the Shelf annotators' head convention, which is
/// not anatomical; FitHeadModel calibrates them against matched GT. The defaults are
/// anatomical placeholders (bottom a little below the ears, top ~12 cm above them).
struct HeadModel {
  // Defaults: fitted with `tcap eval shelf --fit-head` on Shelf frames 0-149 (228 matched
  // person-frames of tcap replay output); they encode where the Shelf annotators put the
  // head joints relative to the BODY_25 ears, and transfer to other frames.
  double up_blend = 1.0;
  double bottom_up = -0.107;
  double bottom_forward = 0.006;
  double top_up = 0.108;
  double top_forward = 0.004;
};

/// Where the Shelf annotators put hips and shoulders relative to OpenPose's BODY_25 ones:
/// lower along the torso's up axis (MidHip -> Neck). Measured on Shelf frames 0-149 as the
/// mean GT-minus-prediction offset in a body frame: hips 5.5-6.5 cm down, shoulders ~3 cm
/// down, lateral and forward offsets under 2 cm (so left out). Applied by the kHeadFrame
/// conversion only; kReference stays FORMAT.md 7 verbatim. Zero both to disable.
struct ShelfJointOffsets {
  double hip_down = 0.06;       ///< metres, RHip, LHip and the pelvis (MidHip)
  double shoulder_down = 0.03;  ///< metres, RShoulder and LShoulder
};

/// Which joints the head-frame origin came from, best first. Fallback origins are shifted
/// by fixed anthropometric offsets towards where the ear centre would be.
enum class HeadOriginSource { kEars, kEyes, kNose, kOneEar, kNeck, kNone };

/// A head coordinate frame in world metres; `up` and `forward` are orthonormal.
struct HeadFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
  HeadOriginSource source = HeadOriginSource::kNone;
  /// True when both ears, the nose, the neck and the mid-hip were all present, i.e. no
  /// fallback was used anywhere. FitHeadModel prefers such samples.
  bool complete = false;
};

/// Builds the head frame of a BODY_25 skeleton (joints with confidence <= 0 are missing):
/// * origin: ear centre; else eye centre, nose, one ear, or neck + 0.20 m * torso up;
/// * up: normalize(up_blend * head_up + (1 - up_blend) * torso_up), where torso_up is
///   MidHip->Neck (world z if missing) and head_up is origin - neck with its component along
///   the ear-ear axis removed (so it is perpendicular to that axis and points away from the
///   neck; eye or shoulder axes stand in for missing ears);
/// * forward: the face direction (nose, else eyes, relative to the ear centre), else
///   lateral axis x up, else the torso face direction of FORMAT.md 7; orthogonalised to up.
/// @throws std::invalid_argument if the skeleton has fewer than 19 joints.
HeadFrame ComputeHeadFrame(const Skeleton3D& body25, double up_blend);

/// Converts a BODY_25 skeleton to SHELF15 (FORMAT.md 7, applied to BODY_25 directly): limbs,
/// hips and shoulders are copied, Shelf 14 (pelvis) = MidHip (not the mean of the hips),
/// and Shelf 12/13 come from the chosen head model. kReference uses the joints as stored,
/// whatever their confidence, as the reference evaluator has no notion of missing joints.
/// @throws std::invalid_argument if the skeleton has fewer than 19 joints.
Shelf15Pose Body25ToShelf15(const Skeleton3D& body25, HeadModelKind kind, const HeadModel& model = HeadModel{},
                            const ShelfJointOffsets& offsets = ShelfJointOffsets{});

/// Result of a head-model calibration.
struct HeadModelFit {
  HeadModel model;
  int samples = 0;          ///< matched pairs used
  double rms_bottom = 0.0;  ///< RMS 3D residual of Shelf 12 (m) with the chosen blend
  double rms_top = 0.0;     ///< RMS 3D residual of Shelf 13 (m)
  /// (up_blend, RMS over both head joints) for every blend weight tried.
  std::vector<std::pair<double, double>> rms_by_blend;
};

/// The blend weights FitHeadModel tries by default.
std::vector<double> DefaultHeadBlendWeights();

/// Fits the four HeadModel coefficients to GT Shelf 12 and 13 by linear least squares, for
/// each blend weight, keeping the blend with the smallest total squared residual. Because
/// up and forward are orthonormal per sample, the least-squares coefficients are the mean
/// projections of (GT joint - origin) on up and on forward. Only `complete` head frames are
/// used when there is at least one; otherwise every frame with an origin.
/// @throws std::invalid_argument if no pair has a usable head frame or `blends` is empty.
HeadModelFit FitHeadModelToPoses(const std::vector<std::pair<Skeleton3D, Shelf15Pose>>& matched,
                                 const std::vector<double>& blends = DefaultHeadBlendWeights());

}  // namespace tcap
