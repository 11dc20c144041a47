#pragma once
/// @file Loads an official SMPL-X model file (Pavlakos et al., "Expressive Body Capture: 3D
/// Hands, Face, and Body from a Single Image", CVPR 2019; https://smpl-x.is.tue.mpg.de) into
/// BodyModelData. The file is the .npz release (SMPLX_NEUTRAL.npz, SMPLX_MALE.npz, ...), read
/// with npz_reader.h; the keys and their layout are those of the smplx Python package:
///
///   v_template (V x 3, m), f (F x 3), J_regressor (55 x V, dense), kintree_table (2 x 55,
///   first row the parents, root -1 or 4294967295), weights (V x 55), shapedirs (V x 3 x N:
///   N = 20 in v1.0 = 10 shape + 10 expression, N = 400 in v1.1 = 300 shape + 100
///   expression), posedirs (V x 3 x 486), hands_meanl / hands_meanr (45), lmk_faces_idx
///   (51), lmk_bary_coords (51 x 3), dynamic_lmk_faces_idx (79 x 17) and
///   dynamic_lmk_bary_coords (79 x 17 x 3). Other keys (vt, ft, hands_components*, ...) are
///   ignored.
///
/// tcap uses the first 10 shape and the first 10 expression directions. The rest joints
/// are regressed from the shaped mesh as in SMPL-X (J = J_regressor (T + S beta + E psi)),
/// so joint_template = J_regressor T and the joint directions are J_regressor S, J_regressor E.

#include <array>
#include <string>

#include "common/body_model/body_model.h"
#include "common/io/io_error.h"

namespace tcap {

/// Vertex ids of the keypoints SMPL-X places on its surface. The defaults are those of the
/// official topology (V = 10475; the smplx package's vertex_ids["smplx"]); a model with
/// another topology (e.g. a test model) passes its own.
struct SmplxKeypointVertices {
  int nose = 9120;
  int right_eye = 9929;
  int left_eye = 9448;
  int right_ear = 616;
  int left_ear = 6;
  int left_big_toe = 5770;
  int left_small_toe = 5780;
  int left_heel = 8846;
  int right_big_toe = 8463;
  int right_small_toe = 8474;
  int right_heel = 8635;
  /// Fingertips in OpenPose finger order: thumb, index, middle, ring, pinky.
  std::array<int, 5> left_fingertips = {5361, 4933, 5058, 5169, 5286};
  std::array<int, 5> right_fingertips = {8079, 7669, 7794, 7905, 8022};
};

/// How LoadSmplxModel builds the model; the defaults suit the official files.
struct SmplxFileOptions {
  SmplxKeypointVertices keypoint_vertices;
  /// Row of dynamic_lmk_faces_idx used for the jaw contour (iBUG points 0-16). SMPL-X picks
  /// the row from the head's yaw at run time; tcap's keypoints are fixed points of the
  /// model, so it uses one row. In the smplx package's indexing, row 0 is yaw 0 (frontal),
  /// rows 1..39 are yaw +1..+39 degrees and rows 40..78 are yaw -1..-39 degrees.
  int contour_yaw_bin = 0;
  /// Whether to load posedirs (the pose correctives). Without them the mesh of
  /// BodyModel::Pose has no correctives; fitting (ModelPointEvaluator) never uses them, and
  /// skipping them saves about 120 MB and the time to inflate them.
  bool load_pose_correctives = true;
  /// BodyModelData::name; empty: the file's path.
  std::string name;
};

/// Reads an SMPL-X .npz model file.
/// Keypoints: body25 in OpenPose BODY_25 order (joints for neck, shoulders, elbows, wrists,
/// pelvis as MidHip, hips, knees and ankles; surface vertices for nose, eyes, ears, toes and
/// heels), the hands in OpenPose hand order (the wrist and finger joints, fingertip
/// vertices), face68 in iBUG order: points 17-67 are the 51 static landmarks (barycentric
/// points on f[lmk_faces_idx]), points 0-16 the jaw contour of the dynamic embedding at
/// options.contour_yaw_bin (a simplification: SMPL-X moves the contour with the head's yaw).
/// @throws IoError naming the file, the key and the fix when the file is missing or not an
/// .npz archive (a .pkl file must be converted to .npz first), a key is missing or has the
/// wrong shape or dtype, the file is an SMPL / SMPL-H / FLAME model rather than SMPL-X, the
/// kinematic tree differs from smplx::Parents(), an index is out of range, or an option
/// names a vertex or yaw bin the model lacks.
BodyModelData LoadSmplxModel(const std::string& npz_path, const SmplxFileOptions& options = {});

/// LoadSmplxModel, then BodyModel's own checks (skinning weights summing to 1, finite values).
/// @throws IoError as LoadSmplxModel, and naming the file when BodyModel rejects the data.
BodyModel LoadSmplxBodyModel(const std::string& npz_path, const SmplxFileOptions& options = {});

}  // namespace tcap
