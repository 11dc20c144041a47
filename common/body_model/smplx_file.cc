#include "common/body_model/smplx_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/body_model/npz_reader.h"

namespace tcap {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr int kJoints = smplx::kJointCount;
constexpr int kPoseBasis = 9 * (kJoints - 1);  // 486
constexpr int kStaticLandmarks = 51;            // iBUG points 17-67
constexpr int kContourLandmarks = 17;           // iBUG points 0-16
constexpr int kYawBins = 79;

const char* const kReleaseHint =
    "use an SMPL-X .npz model file (SMPLX_NEUTRAL.npz, SMPLX_MALE.npz or SMPLX_FEMALE.npz from "
    "https://smpl-x.is.tue.mpg.de, v1.0 or v1.1)";

/// What a model with `joints` joints or `vertices` vertices most likely is, or "".
std::string Identify(int64_t joints, int64_t vertices) {
  if (joints == 24) return "24 joints: this is an SMPL model, not SMPL-X (55 joints)";
  if (joints == 52) return "52 joints: this is an SMPL-H model, not SMPL-X (55 joints)";
  if (joints == 16) return "16 joints: this is a MANO hand model, not SMPL-X (55 joints)";
  if (joints == 5) return "5 joints: this is a FLAME head model, not SMPL-X (55 joints)";
  if (vertices == 6890) return "6890 vertices: this is an SMPL or SMPL-H mesh, not SMPL-X (10475)";
  if (vertices == 5023) return "5023 vertices: this is a FLAME head mesh, not SMPL-X (10475)";
  if (vertices == 778) return "778 vertices: this is a MANO hand mesh, not SMPL-X (10475)";
  return "";
}

/// A dimension or count as message text.
std::string Dims(int64_t v) { return std::to_string(v); }

/// `v` as the file most likely meant it: an integer when integral, else with full precision.
std::string Number(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e18) return std::to_string(static_cast<int64_t>(v));
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

/// The keys of one SMPL-X file, read with checks whose messages name the file and the key.
class SmplxReader {
 public:
  explicit SmplxReader(const std::string& path) : path_(path), npz_(NpzFile::Read(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw IoError(path_ + ": key '" + key + "': " + what);
  }
  [[noreturn]] void FailFile(const std::string& what) const { throw IoError(path_ + ": " + what); }

  /// The shape of `key` (read from its header only), after checking that it exists and
  /// has a numeric dtype.
  std::vector<int64_t> Shape(const std::string& key) const {
    if (!npz_.Has(key)) {
      Fail(key, "missing; " + std::string(kReleaseHint) + " (SMPL-X files hold v_template, f, J_regressor, "
                "kintree_table, weights, shapedirs, posedirs, hands_meanl/r and the landmark embedding)");
    }
    const NpyHeader header = npz_.Header(key);
    if (!header.supported) {
      try {
        npz_.Load(key);  // throws the reader's explanation, naming the file and the entry
      } catch (const IoError& e) {
        throw IoError(std::string(e.what()) + "; " + kReleaseHint);
      }
    }
    return header.shape;
  }

  /// Checks the shape of `key` against `expected` (-1: any) and loads it; `meaning` spells
  /// the expected shape for the message, `hint` is appended to it.
  NpyArray Load(const std::string& key, const std::vector<int64_t>& expected, const std::string& meaning,
                const std::string& hint = "") const {
    const std::vector<int64_t> shape = Shape(key);
    bool ok = shape.size() == expected.size();
    for (size_t i = 0; ok && i < shape.size(); ++i) ok = expected[i] < 0 || shape[i] == expected[i];
    if (!ok) {
      Fail(key, "has shape " + NpyShapeString(shape) + ", expected " + meaning + "; " +
                    (hint.empty() ? std::string(kReleaseHint) : hint));
    }
    NpyArray array = npz_.Load(key);
    if (!std::all_of(array.values.begin(), array.values.end(), [](double v) { return std::isfinite(v); })) {
      Fail(key, "has non-finite values (NaN or infinity); the file is corrupt, download it again");
    }
    return array;
  }

  /// values[i] of `array` as an index in [0, bound); `what` names the range for the message.
  int Index(const NpyArray& array, size_t i, int64_t bound, const std::string& key, const std::string& what) const {
    const double v = array.values[i];
    if (v != std::floor(v) || v < 0 || v >= static_cast<double>(bound)) {
      Fail(key, "value " + Number(v) + " at flat index " + std::to_string(i) + " is not " + what + " (0.." +
                    std::to_string(bound - 1) + "); the file is corrupt or not an SMPL-X model");
    }
    return static_cast<int>(v);
  }

 private:
  std::string path_;
  NpzFile npz_;
};

/// Checks the kinematic tree (first row of kintree_table) against smplx::Parents().
void CheckKinematicTree(const SmplxReader& r, const NpyArray& kintree) {
  const auto& parents = smplx::Parents();
  for (int j = 0; j < kJoints; ++j) {
    const double p = kintree.values[j];
    const bool ok = j == 0 ? (p < 0 || p >= 4294967295.0) : p == parents[j];
    if (!ok) {
      r.Fail("kintree_table", "joint " + std::to_string(j) + " (" + std::string(smplx::JointName(j)) + ") has parent " +
                                  Number(p) + ", SMPL-X has " +
                                  std::to_string(parents[j]) + "; " + kReleaseHint);
    }
  }
}

/// Checks that the keypoint vertex ids of `options` lie in a V-vertex model and that its
/// contour yaw bin is one of the embedding's 79 rows.
void CheckOptions(const SmplxReader& r, const SmplxFileOptions& options, int64_t V) {
  const SmplxKeypointVertices& k = options.keypoint_vertices;
  std::vector<std::pair<std::string, int>> ids = {
      {"nose", k.nose},           {"right_eye", k.right_eye},           {"left_eye", k.left_eye},
      {"right_ear", k.right_ear}, {"left_ear", k.left_ear},             {"left_big_toe", k.left_big_toe},
      {"left_small_toe", k.left_small_toe}, {"left_heel", k.left_heel}, {"right_big_toe", k.right_big_toe},
      {"right_small_toe", k.right_small_toe}, {"right_heel", k.right_heel}};
  for (int f = 0; f < 5; ++f) {
    ids.push_back({"left_fingertips[" + std::to_string(f) + "]", k.left_fingertips[f]});
    ids.push_back({"right_fingertips[" + std::to_string(f) + "]", k.right_fingertips[f]});
  }
  for (const auto& [name, id] : ids) {
    if (id < 0 || id >= V) {
      r.FailFile("SmplxFileOptions::keypoint_vertices." + name + " = " + std::to_string(id) +
                 " is not a vertex of this model (it has " + Dims(V) +
                 " vertices; the defaults are the official 10475-vertex topology's); pass this model's ids");
    }
  }
  if (options.contour_yaw_bin < 0 || options.contour_yaw_bin >= kYawBins) {
    r.FailFile("SmplxFileOptions::contour_yaw_bin = " + std::to_string(options.contour_yaw_bin) +
               " is outside the 79 rows of dynamic_lmk_faces_idx; use 0 (frontal) .. 78");
  }
}

/// A barycentric point on triangle `face` (zero weights left out); `key` and `row` name the
/// coordinates in the error raised when all three are zero.
ModelPoint BarycentricPoint(const SmplxReader& r, const Eigen::Matrix3Xi& faces, int face, const double* bary,
                            const std::string& key, size_t row) {
  ModelPoint p;
  for (int a = 0; a < 3; ++a) {
    if (bary[a] != 0.0) p.vertices.push_back({faces(a, face), bary[a]});
  }
  if (p.vertices.empty()) r.Fail(key, "row " + std::to_string(row) + " is all zero; the file is corrupt");
  return p;
}

/// The 21 OpenPose hand keypoints of one hand: wrist, then per finger (thumb, index,
/// middle, ring, pinky) its three joints and the fingertip vertex.
std::vector<ModelPoint> HandKeypoints(int wrist, int first_joint, const std::array<int, 5>& tips) {
  // SMPL-X stores the fingers as index, middle, pinky, ring, thumb (3 joints each).
  const std::array<int, 5> finger_block = {4, 0, 1, 3, 2};
  std::vector<ModelPoint> out = {ModelPoint::Joint(wrist)};
  for (int f = 0; f < 5; ++f) {
    const int first = first_joint + 3 * finger_block[f];
    for (int k = 0; k < 3; ++k) out.push_back(ModelPoint::Joint(first + k));
    out.push_back(ModelPoint::Vertex(tips[f]));
  }
  return out;
}

/// The 25 OpenPose BODY_25 keypoints (Body25Layout() order): SMPL-X joints where BODY_25
/// has a joint centre, surface vertices for nose, eyes, ears, toes and heels.
std::vector<ModelPoint> Body25Keypoints(const SmplxKeypointVertices& k) {
  using smplx::Joint;
  auto J = [](Joint j) { return ModelPoint::Joint(j); };
  auto V = [](int v) { return ModelPoint::Vertex(v); };
  return {V(k.nose),           J(smplx::kNeck),      J(smplx::kRightShoulder), J(smplx::kRightElbow),
          J(smplx::kRightWrist), J(smplx::kLeftShoulder), J(smplx::kLeftElbow), J(smplx::kLeftWrist),
          J(smplx::kPelvis),   J(smplx::kRightHip),  J(smplx::kRightKnee),     J(smplx::kRightAnkle),
          J(smplx::kLeftHip),  J(smplx::kLeftKnee),  J(smplx::kLeftAnkle),     V(k.right_eye),
          V(k.left_eye),       V(k.right_ear),       V(k.left_ear),            V(k.left_big_toe),
          V(k.left_small_toe), V(k.left_heel),       V(k.right_big_toe),       V(k.right_small_toe),
          V(k.right_heel)};
}

/// Face68: the jaw contour (points 0-16) from one row of the dynamic embedding, then the
/// 51 static landmarks (points 17-67).
std::vector<ModelPoint> Face68Keypoints(const SmplxReader& r, const Eigen::Matrix3Xi& faces, int yaw_bin) {
  const int64_t F = faces.cols();
  const std::string f_range = "a triangle of f";
  const NpyArray lmk_faces = r.Load("lmk_faces_idx", {kStaticLandmarks}, "(51,): the static landmarks");
  const NpyArray lmk_bary = r.Load("lmk_bary_coords", {kStaticLandmarks, 3}, "(51, 3)");
  const NpyArray dyn_faces =
      r.Load("dynamic_lmk_faces_idx", {kYawBins, kContourLandmarks}, "(79, 17): 79 yaw bins x 17 contour points");
  const NpyArray dyn_bary = r.Load("dynamic_lmk_bary_coords", {kYawBins, kContourLandmarks, 3}, "(79, 17, 3)");
  std::vector<ModelPoint> out;
  for (int i = 0; i < kContourLandmarks; ++i) {
    const size_t at = static_cast<size_t>(yaw_bin) * kContourLandmarks + i;
    const int face = r.Index(dyn_faces, at, F, "dynamic_lmk_faces_idx", f_range);
    out.push_back(BarycentricPoint(r, faces, face, &dyn_bary.values[3 * at], "dynamic_lmk_bary_coords", at));
  }
  for (int i = 0; i < kStaticLandmarks; ++i) {
    const int face = r.Index(lmk_faces, i, F, "lmk_faces_idx", f_range);
    out.push_back(BarycentricPoint(r, faces, face, &lmk_bary.values[3 * i], "lmk_bary_coords", i));
  }
  return out;
}

/// Whether `path` ends in ".pkl" (any case).
bool EndsWithPkl(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
  return tail == ".pkl";
}

/// Refuses the .pkl release, naming the conversion to .npz.
void RejectPickle(const std::string& path) {
  if (EndsWithPkl(path)) {
    throw IoError(path + ": .pkl model files are Python pickles (with chumpy and scipy objects) that tcap "
                  "cannot read; use the .npz file of the same SMPL-X release, or convert the .pkl: load it in "
                  "Python (pickle, encoding='latin1'), make every value a dense numpy array (J_regressor via "
                  ".toarray()) and np.savez them under the same keys");
  }
}

/// The vertex count V, after checking that the file is an SMPL-X model (55 joints, SMPL-X's
/// joint tree) and that `options` fit its vertices.
int64_t CheckTopology(const SmplxReader& r, const SmplxFileOptions& options) {
  const std::vector<int64_t> vt_shape = r.Shape("v_template");
  if (vt_shape.size() != 2 || vt_shape[1] != 3) {
    r.Fail("v_template", "has shape " + NpyShapeString(vt_shape) + ", expected (V, 3); " + kReleaseHint);
  }
  const int64_t V = vt_shape[0];
  const std::vector<int64_t> kt_shape = r.Shape("kintree_table");
  if (kt_shape.size() == 2 && kt_shape[0] == 2 && kt_shape[1] != kJoints) {
    const std::string what = Identify(kt_shape[1], V);
    r.Fail("kintree_table", "has " + Dims(kt_shape[1]) + " joints, SMPL-X has 55" + (what.empty() ? "" : ": " + what) +
                                "; " + kReleaseHint);
  }
  CheckKinematicTree(r, r.Load("kintree_table", {2, kJoints}, "(2, 55): parents and joint ids"));
  {
    const std::string what = Identify(kJoints, V);
    if (!what.empty()) r.Fail("v_template", "has " + what + "; " + kReleaseHint);
  }
  CheckOptions(r, options, V);
  return V;
}

/// The template vertices and the triangles.
void ReadMesh(const SmplxReader& r, int64_t V, BodyModelData* d) {
  const NpyArray vt = r.Load("v_template", {V, 3}, "(V, 3)");
  // C-order (V, 3) is the memory layout of a column-major 3 x V matrix.
  d->vertex_template = Eigen::Map<const Eigen::Matrix3Xd>(vt.values.data(), 3, V);
  const NpyArray f = r.Load("f", {-1, 3}, "(F, 3): vertex indices of the triangles");
  d->faces.resize(3, f.shape[0]);
  for (int64_t t = 0; t < f.shape[0]; ++t) {
    for (int a = 0; a < 3; ++a) d->faces(a, t) = r.Index(f, 3 * t + a, V, "f", "a vertex of v_template");
  }
}

/// Skinning weights: V x 55, only nonzero influences kept.
void ReadSkinning(const SmplxReader& r, int64_t V, BodyModelData* d) {
  const NpyArray w = r.Load("weights", {V, kJoints}, "(V, 55) = (" + Dims(V) + ", 55): per-vertex skinning weights");
  d->skin.resize(V);
  for (int64_t v = 0; v < V; ++v) {
    for (int j = 0; j < kJoints; ++j) {
      const double weight = w.values[v * kJoints + j];
      if (weight != 0.0) d->skin[v].push_back({j, weight});
    }
  }
}

/// Shape and expression directions: shapedirs[v][a][c] -> row 3 v + a, column c; the
/// expression columns start where the release (v1.0 or v1.1) puts them.
void ReadShapeDirections(const SmplxReader& r, int64_t V, BodyModelData* d) {
  const std::vector<int64_t> s_shape = r.Shape("shapedirs");
  if (s_shape.size() != 3 || s_shape[0] != V || s_shape[1] != 3) {
    r.Fail("shapedirs", "has shape " + NpyShapeString(s_shape) + ", expected (V, 3, N) = (" + Dims(V) + ", 3, N); " +
                            kReleaseHint);
  }
  const int64_t N = s_shape[2];
  if (N != 20 && N != 400) {
    r.Fail("shapedirs", "has " + Dims(N) + " directions; SMPL-X v1.0 files have 20 (10 shape + 10 expression) and "
                        "v1.1 files 400 (300 shape + 100 expression); other widths (e.g. 10 or 300 of SMPL / "
                        "SMPL-H, which have no expression space) are not SMPL-X; " + kReleaseHint);
  }
  const int64_t expression_first = N == 20 ? 10 : 300;
  const NpyArray s = r.Load("shapedirs", {V, 3, N}, "(V, 3, N)");
  const Eigen::Map<const RowMajorMatrix> dirs(s.values.data(), 3 * V, N);
  d->shape_dirs = dirs.leftCols(smplx::kShapeCount);
  d->expression_dirs = dirs.middleCols(expression_first, smplx::kExpressionCount);
}

/// Joint regression from the shaped mesh: J = J_regressor (T + S beta + E psi), so the
/// joints' template and directions (needs the mesh and the shape directions read).
void ReadJointRegressor(const SmplxReader& r, int64_t V, BodyModelData* d) {
  const std::vector<int64_t> j_shape = r.Shape("J_regressor");
  if (j_shape.size() == 2 && j_shape[0] != kJoints) {
    const std::string what = Identify(j_shape[0], V);
    r.Fail("J_regressor", "has " + Dims(j_shape[0]) + " rows (joints), SMPL-X has 55" +
                              (what.empty() ? "" : ": " + what) + "; " + kReleaseHint);
  }
  const NpyArray jr = r.Load("J_regressor", {kJoints, V}, "(55, V) = (55, " + Dims(V) + "), dense",
                             "a sparse J_regressor must be saved dense (.toarray()); " + std::string(kReleaseHint));
  d->joint_template.setZero(3, kJoints);
  d->joint_shape_dirs.setZero(3 * kJoints, smplx::kShapeCount);
  d->joint_expression_dirs.setZero(3 * kJoints, smplx::kExpressionCount);
  for (int j = 0; j < kJoints; ++j) {
    for (int64_t v = 0; v < V; ++v) {
      const double w = jr.values[j * V + v];
      if (w == 0.0) continue;
      d->joint_template.col(j) += w * d->vertex_template.col(v);
      d->joint_shape_dirs.middleRows<3>(3 * j) += w * d->shape_dirs.middleRows<3>(3 * v);
      d->joint_expression_dirs.middleRows<3>(3 * j) += w * d->expression_dirs.middleRows<3>(3 * v);
    }
  }
}

/// Pose correctives: posedirs[v][a][k] -> row 3 v + a, column k (k = 9 (j - 1) + 3 r + c).
void ReadPoseCorrectives(const SmplxReader& r, int64_t V, BodyModelData* d) {
  const NpyArray p = r.Load("posedirs", {V, 3, kPoseBasis}, "(V, 3, 486) = (" + Dims(V) + ", 3, 486)",
                            "SMPL has 207 correctives (23 joints) and SMPL-H 459 (51 joints), SMPL-X 486 (54 "
                            "joints); " + std::string(kReleaseHint));
  d->pose_dirs = Eigen::Map<const RowMajorMatrix>(p.values.data(), 3 * V, kPoseBasis);
}

/// Hand pose means (the PCA means of MANO's hand poses).
void ReadHandMeans(const SmplxReader& r, BodyModelData* d) {
  const NpyArray left_mean = r.Load("hands_meanl", {45}, "(45,): 15 left-hand joints x 3");
  const NpyArray right_mean = r.Load("hands_meanr", {45}, "(45,): 15 right-hand joints x 3");
  d->left_hand_mean = Eigen::Map<const Eigen::Matrix<double, 45, 1>>(left_mean.values.data());
  d->right_hand_mean = Eigen::Map<const Eigen::Matrix<double, 45, 1>>(right_mean.values.data());
}

/// The keypoint sets: BODY_25, both hands and Face68 (from the landmark embedding).
void AddKeypoints(const SmplxReader& r, const SmplxFileOptions& options, BodyModelData* d) {
  const SmplxKeypointVertices& k = options.keypoint_vertices;
  d->keypoints.body25 = Body25Keypoints(k);
  d->keypoints.left_hand = HandKeypoints(smplx::kLeftWrist, smplx::kLeftHandFirstJoint, k.left_fingertips);
  d->keypoints.right_hand = HandKeypoints(smplx::kRightWrist, smplx::kRightHandFirstJoint, k.right_fingertips);
  d->keypoints.face68 = Face68Keypoints(r, d->faces, options.contour_yaw_bin);
}

}  // namespace

BodyModelData LoadSmplxModel(const std::string& npz_path, const SmplxFileOptions& options) {
  RejectPickle(npz_path);
  const SmplxReader r(npz_path);
  BodyModelData d;
  d.name = options.name.empty() ? npz_path : options.name;
  const int64_t V = CheckTopology(r, options);
  ReadMesh(r, V, &d);
  ReadSkinning(r, V, &d);
  ReadShapeDirections(r, V, &d);
  ReadJointRegressor(r, V, &d);
  if (options.load_pose_correctives) ReadPoseCorrectives(r, V, &d);
  ReadHandMeans(r, &d);
  AddKeypoints(r, options, &d);
  return d;
}

BodyModel LoadSmplxBodyModel(const std::string& npz_path, const SmplxFileOptions& options) {
  BodyModelData data = LoadSmplxModel(npz_path, options);
  try {
    return BodyModel(std::move(data));
  } catch (const std::invalid_argument& e) {
    throw IoError(npz_path + ": " + e.what() + "; the file's arrays are inconsistent: " + kReleaseHint);
  }
}

}  // namespace tcap
