#pragma once
/// @file The body mesh an animation export carries (glTF, FBX): the body model's surface
/// at rest in a person's shape, bound to the exported joints (humanoid_joints.h) by the
/// model's own skinning weights, with the model's expression directions as morph targets.
///
/// Vertices are those the model's faces use (the built-in model's marker vertices, used by
/// no face, are left out), in model order. Each keeps its four largest weights, scaled to
/// sum to 1 (the joint limit of glTF's JOINTS_0 and of most engines; SMPL-X itself gives
/// few vertices more than four). Weights of the joints an export leaves out (the jaw and
/// eyes) go to the head, so the jaw opening of a fit is not in the mesh.
/// A morph target per expression coefficient that moves the mesh (the official SMPL-X
/// files: 10; the built-in model's expressions move only its face markers: none).
/// Without pose correctives: the mesh is plain linear blend skinning, as engines play it.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/body_model/body_model.h"

namespace tcap::exporter {

/// A vertex's influences: joints (indices into HumanoidJoints()) and weights (sum 1;
/// unused slots have weight 0 and joint 0).
struct VertexInfluences {
  std::array<int, 4> joints = {0, 0, 0, 0};
  std::array<double, 4> weights = {0, 0, 0, 0};
};

/// The rest mesh of one person.
struct SkinnedMesh {
  Eigen::Matrix3Xd vertices;  ///< 3 x V, model frame (m), shaped, T-pose
  Eigen::Matrix3Xi faces;     ///< 3 x F indices into vertices, the model's winding
  std::vector<VertexInfluences> influences;  ///< one per vertex
  /// Per morph target: 3 x V displacement at coefficient 1 (model frame, m).
  std::vector<Eigen::Matrix3Xd> morph_targets;
  /// Expression coefficient of each morph target (PoseSource::expression index).
  std::vector<int> morph_expression;

  int vertex_count() const { return static_cast<int>(vertices.cols()); }
};

/// The mesh of `model` in the shape `betas`.
/// @throws std::invalid_argument when the model has no faces.
SkinnedMesh MakeSkinnedMesh(const BodyModel& model, const Eigen::Matrix<double, smplx::kShapeCount, 1>& betas);

}  // namespace tcap::exporter
