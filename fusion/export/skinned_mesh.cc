#include "fusion/export/skinned_mesh.h"

#include <algorithm>
#include <stdexcept>

#include "fusion/export/humanoid_joints.h"

namespace tcap::exporter {
namespace {

/// The exported joint (HumanoidJoints() index) of every SMPL-X joint: itself, or its
/// nearest exported ancestor (the head for the jaw and eyes).
std::array<int, smplx::kJointCount> ExportedJointOf() {
  std::array<int, smplx::kJointCount> of;
  of.fill(-1);
  const std::vector<HumanoidJoint>& humanoid = HumanoidJoints();
  for (size_t i = 0; i < humanoid.size(); ++i) of[humanoid[i].smplx_joint] = static_cast<int>(i);
  for (int j = 0; j < smplx::kJointCount; ++j)  // parents come first, so theirs is known
    if (of[j] < 0) of[j] = of[smplx::Parents()[j]];
  return of;
}

/// The four largest of `skin` (exported joints, merged), scaled to sum to 1.
VertexInfluences TopFour(const std::vector<SkinInfluence>& skin, const std::array<int, smplx::kJointCount>& of) {
  std::vector<std::pair<double, int>> merged;  // (weight, exported joint)
  for (const SkinInfluence& s : skin) {
    const int j = of[s.joint];
    auto it = std::find_if(merged.begin(), merged.end(), [j](const auto& m) { return m.second == j; });
    if (it == merged.end()) merged.push_back({s.weight, j});
    else it->first += s.weight;
  }
  std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  VertexInfluences out;
  double sum = 0;
  for (size_t k = 0; k < std::min<size_t>(4, merged.size()); ++k) sum += merged[k].first;
  for (size_t k = 0; k < std::min<size_t>(4, merged.size()); ++k) {
    out.joints[k] = merged[k].second;
    out.weights[k] = merged[k].first / sum;
  }
  return out;
}

}  // namespace

SkinnedMesh MakeSkinnedMesh(const BodyModel& model, const Eigen::Matrix<double, smplx::kShapeCount, 1>& betas) {
  const BodyModelData& data = model.data();
  if (data.faces.cols() == 0) throw std::invalid_argument("body model " + data.name + ": no faces, no mesh to export");
  std::vector<int> new_index(model.vertex_count(), -1);
  std::vector<int> kept;  // model vertex of each mesh vertex, in model order
  for (int i = 0; i < data.faces.size(); ++i) new_index[data.faces.data()[i]] = 0;
  for (int v = 0; v < model.vertex_count(); ++v)
    if (new_index[v] == 0) {
      new_index[v] = static_cast<int>(kept.size());
      kept.push_back(v);
    }
  BodyModelParams shape;
  shape.betas = betas;
  const Eigen::Matrix3Xd rest = model.Pose(shape, true).vertices;  // zero pose: the shaped T-pose
  const std::array<int, smplx::kJointCount> of = ExportedJointOf();
  SkinnedMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(kept.size()));
  for (size_t i = 0; i < kept.size(); ++i) {
    mesh.vertices.col(i) = rest.col(kept[i]);
    mesh.influences.push_back(TopFour(data.skin[kept[i]], of));
  }
  mesh.faces = data.faces;
  for (int i = 0; i < mesh.faces.size(); ++i) mesh.faces.data()[i] = new_index[mesh.faces.data()[i]];
  for (int e = 0; e < data.expression_dirs.cols(); ++e) {
    Eigen::Matrix3Xd delta(3, mesh.vertex_count());
    for (size_t i = 0; i < kept.size(); ++i) delta.col(i) = data.expression_dirs.block<3, 1>(3 * kept[i], e);
    if (delta.cwiseAbs().maxCoeff() < 1e-9) continue;  // moves only markers, or nothing
    mesh.morph_targets.push_back(delta);
    mesh.morph_expression.push_back(e);
  }
  return mesh;
}

}  // namespace tcap::exporter
