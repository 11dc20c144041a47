#pragma once
/// @file The per-frame SMPL-X output: `<dir>/smpl/000042.json`, a JSON list with one object
/// per fitted person, readable both by EasyMocap-style tools and by smplx-style tools:
///
///   {"id": 3,
///    "Rh": [[3]], "Th": [[3]], "poses": [[165]], "shapes": [[10]], "expression": [[10]],
///    "global_orient": [3], "body_pose": [63], "left_hand_pose": [45], "right_hand_pose": [45],
///    "jaw_pose": [3], "leye_pose": [3], "reye_pose": [3], "betas": [10], "transl": [3],
///    "joints3d": [[x, y, z] x 55],
///    "keypoints3d": [[x, y, z, confidence], ...]}      (only when the person has keypoints)
///
/// Angles are axis-angle vectors in radians, lengths metres, in the world frame of the
/// calibration. The smplx-style fields are tcap's BodyModelParams as they are (hand poses
/// absolute, i.e. smplx with flat_hand_mean = true and use_pca = false).
///
/// EasyMocap's fields (EasyMocap's SMPL-X body model with full 45-value hand poses):
///  - Rh = global_orient; poses = the SMPL-X full pose (joints 0..54, 3 values each: body
///    1..21, jaw 22, eyes 23-24, left hand 25..39, right hand 40..54, i.e. smplx's full_pose
///    order) with its first 3 entries zero, because the global rotation lives in Rh;
///    shapes = betas.
///  - Th is NOT transl in general. SMPL-X (and tcap's BodyModel) rotate the body about the
///    rest pelvis joint J0 and then add transl: x = R (v - J0) + J0 + transl. EasyMocap
///    skins with a zero root rotation and then rotates about the model origin:
///    x = R v + Th (its body_model.py; its convert_from_standard_smpl does the same
///    conversion). Both place every vertex identically when Th = transl + J0 - R J0. J0
///    depends on the shape and lies a few decimetres from the model origin (the SMPL-X
///    template's pelvis is well below its origin), so the writer derives it from the posed
///    pelvis, which the root rotation leaves fixed:
///    J0 = joints3d[0] - transl, hence Th = joints3d[0] - R (joints3d[0] - transl).
///    Th equals transl only for R = I (or a model whose rest pelvis is at its origin).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/body_model/smplx_layout.h"

namespace tcap {

/// One fitted person of one frame.
struct FittedPerson {
  int id = 0;  ///< track id, unique within a frame
  BodyModelParams params;
  /// 3 x 55 posed SMPL-X joints (world, m): BodyModel::Pose(params).joints. Column 0 (the
  /// pelvis) must be that of `params`; the writer derives EasyMocap's Th from it.
  Eigen::Matrix3Xd joints;
  /// Optional model keypoints (BODY_25, then hands and face, as the fitting defines them):
  /// x, y, z (m) and a confidence. Written as "keypoints3d" when not empty.
  std::vector<Eigen::Vector4d> keypoints;
};

/// Length of EasyMocap's SMPL-X "poses": 55 joints x 3.
inline constexpr int kSmplxFullPoseSize = 3 * smplx::kJointCount;

/// `<dir>/smpl/<frame, six digits>.json`, e.g. "out/smpl/000042.json".
/// @throws IoError for a negative frame.
std::string SmplFramePath(const std::string& dir, int frame);

/// EasyMocap's Th for `params` (see the file comment): the translation that, applied after
/// rotating about the model origin, places the body where SMPL-X's transl and rotation about
/// the rest pelvis do. `posed_pelvis` is the posed joint 0 (world, m).
Eigen::Vector3d EasyMocapTh(const BodyModelParams& params, const Eigen::Vector3d& posed_pelvis);

/// Writes SmplFramePath(dir, frame), creating `<dir>/smpl` when missing. The file appears
/// atomically: the text goes to a temporary file in the same folder that is then renamed
/// over the target, so a concurrent reader sees the old file or the complete new one,
/// never half a file. Doubles are written with round-trip precision.
/// @throws IoError naming the file and, for bad input, the person and field: a joints
/// matrix that is not 3 x 55, a non-finite value (JSON cannot hold NaN), two people with
/// the same id; or when the folder or file cannot be written. Nothing is written then.
void WriteSmplFrame(const std::string& dir, int frame, const std::vector<FittedPerson>& people);

/// Reads one file written by WriteSmplFrame. The smplx-style fields are the source of
/// truth for `params`; EasyMocap's fields must be present with their exact shapes and finite
/// values but are not read back (they are derived from the others).
/// @throws IoError "<path>: [i].<field>: expected ..., found ..." for invalid JSON, a
/// missing field, a wrong size or nesting, a non-finite value or an id used twice.
std::vector<FittedPerson> ReadSmplFrame(const std::string& path);

}  // namespace tcap
