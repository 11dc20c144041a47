#pragma once
/// @file An SMPL-X-layout body model as data, and its forward pass: shape and expression
/// blend shapes, pose correctives, forward kinematics and linear blend skinning (Loper et
/// al., "SMPL", SIGGRAPH Asia 2015, Eq. 1-4; Pavlakos et al. 2019 for SMPL-X). The same
/// class holds an official SMPL-X file (smplx_file.h) or the built-in model (builtin_model.h).

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "common/body_model/smplx_layout.h"

namespace tcap {

/// One skinning influence: vertex follows `joint` with `weight`.
struct SkinInfluence {
  int joint = 0;
  double weight = 0.0;
};

/// A point of the model: a joint (when `joint` >= 0) or a weighted sum of skinned vertices
/// (a vertex, a barycentric point on a triangle, ...). Weights should sum to 1.
struct ModelPoint {
  int joint = -1;
  std::vector<std::pair<int, double>> vertices;

  static ModelPoint Joint(int j) { return ModelPoint{j, {}}; }
  static ModelPoint Vertex(int v) { return ModelPoint{-1, {{v, 1.0}}}; }
};

/// The keypoints fitting and the synthetic detectors use, defined on the model.
struct ModelKeypoints {
  std::vector<ModelPoint> body25;      ///< 25, in Body25Layout() order
  std::vector<ModelPoint> left_hand;   ///< 21, OpenPose hand order (wrist, thumb 1-4, index 5-8, ... pinky 17-20)
  std::vector<ModelPoint> right_hand;  ///< 21, same order
  std::vector<ModelPoint> face68;      ///< 68, iBUG 300-W order (jaw 0-16, brows 17-26, nose 27-35, eyes 36-47, mouth 48-67)
};

/// Everything that defines a model. V vertices, F triangles; rows 3 v + a of the
/// direction matrices hold coordinate a of vertex v.
struct BodyModelData {
  std::string name;         ///< e.g. "builtin" or the file it was read from
  Eigen::Matrix3Xd vertex_template;  ///< 3 x V rest vertices (m), model frame
  Eigen::MatrixXd shape_dirs;        ///< 3V x 10
  Eigen::MatrixXd expression_dirs;   ///< 3V x 10
  /// 3V x 486 pose correctives, column 9 (j - 1) + 3 r + c multiplying (R_j - I)(r, c) for
  /// joints j = 1..54; empty for a model without correctives.
  Eigen::MatrixXd pose_dirs;
  std::vector<std::vector<SkinInfluence>> skin;  ///< per vertex, nonzero weights only
  Eigen::Matrix3Xi faces;            ///< 3 x F vertex indices
  /// The faces form closed surfaces wound counter-clockwise seen from outside, so a
  /// renderer may skip back faces (RenderMesh::closed). False unless known (the official
  /// SMPL-X files are not checked for it).
  bool closed_mesh = false;
  Eigen::Matrix3Xd joint_template;   ///< 3 x 55 rest joints (m)
  Eigen::MatrixXd joint_shape_dirs;       ///< 165 x 10: rest joints' dependence on betas
  Eigen::MatrixXd joint_expression_dirs;  ///< 165 x 10: rest joints' dependence on expression
  Eigen::Matrix<double, 45, 1> left_hand_mean = Eigen::Matrix<double, 45, 1>::Zero();   ///< prior mean pose
  Eigen::Matrix<double, 45, 1> right_hand_mean = Eigen::Matrix<double, 45, 1>::Zero();  ///< prior mean pose
  ModelKeypoints keypoints;
};

/// A posed body: world joints and rotations, and (optionally) the skinned mesh.
struct PosedBody {
  Eigen::Matrix3Xd joints;  ///< 3 x 55 posed joint positions (m)
  std::array<Eigen::Matrix3d, smplx::kJointCount> rotations;  ///< world rotation of each joint frame
  Eigen::Matrix3Xd vertices;  ///< 3 x V, empty unless the mesh was asked for
};

/// An SMPL-X-layout body model. Immutable after construction; cheap to share by const reference.
class BodyModel {
 public:
  /// @throws std::invalid_argument naming the first inconsistent field of `data`.
  explicit BodyModel(BodyModelData data);

  const BodyModelData& data() const { return data_; }
  const std::string& name() const { return data_.name; }
  int vertex_count() const { return static_cast<int>(data_.vertex_template.cols()); }
  const ModelKeypoints& keypoints() const { return data_.keypoints; }

  /// Rest joints (3 x 55) for the shape and expression of `params`.
  Eigen::Matrix3Xd RestJoints(const BodyModelParams& params) const;
  /// The full forward pass; `with_mesh` adds the skinned vertices (with pose correctives).
  PosedBody Pose(const BodyModelParams& params, bool with_mesh = true) const;
  /// World positions (3 x N) of model points, without pose correctives (see ModelPointEvaluator).
  Eigen::Matrix3Xd Points(const BodyModelParams& params, const std::vector<ModelPoint>& points) const;

 private:
  BodyModelData data_;
};

}  // namespace tcap
