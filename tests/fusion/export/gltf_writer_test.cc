#include "fusion/export/gltf_writer.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <iostream>

#include "common/body_model/builtin_model.h"
#include "fusion/export/bvh_writer.h"
#include "fusion/export/humanoid_joints.h"
#include "fusion/export/run_export.h"
#include "tests/fusion/export/synthetic_run.h"
#include "tests/support/io_test_util.h"

namespace tcap::exporter {
namespace {

using testing_io::ScratchDir;

/// The file read back by tinygltf's own loader (a glTF client, not tcap's writer).
tinygltf::Model Load(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

/// Accessor `a`'s floats (tightly packed, as tcap writes them).
std::vector<float> Floats(const tinygltf::Model& m, int a) {
  const tinygltf::Accessor& accessor = m.accessors[a];
  const tinygltf::BufferView& view = m.bufferViews[accessor.bufferView];
  std::vector<float> out(accessor.count * tinygltf::GetNumComponentsInType(accessor.type));
  std::memcpy(out.data(), m.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset,
              out.size() * sizeof(float));
  return out;
}

std::vector<uint16_t> Joints(const tinygltf::Model& m, int a) {
  const tinygltf::Accessor& accessor = m.accessors[a];
  const tinygltf::BufferView& view = m.bufferViews[accessor.bufferView];
  std::vector<uint16_t> out(accessor.count * 4);
  std::memcpy(out.data(), m.buffers[view.buffer].data.data() + view.byteOffset, out.size() * sizeof(uint16_t));
  return out;
}

/// World transforms (glTF frame) of the joint nodes at key `key`, from the file's node
/// rest translations and animation samplers (forward kinematics as a glTF player does it).
std::vector<Eigen::Isometry3d> NodeWorld(const tinygltf::Model& m, int key, int joints) {
  std::vector<Eigen::Isometry3d> local(joints, Eigen::Isometry3d::Identity());
  for (int j = 0; j < joints; ++j) local[j].translation() = Eigen::Vector3d(m.nodes[j].translation.data());
  for (const tinygltf::AnimationChannel& c : m.animations[0].channels) {
    if (c.target_node >= joints) continue;
    const std::vector<float> v = Floats(m, m.animations[0].samplers[c.sampler].output);
    if (c.target_path == "translation")
      local[c.target_node].translation() = Eigen::Vector3f(&v[3 * key]).cast<double>();
    if (c.target_path == "rotation")
      local[c.target_node].linear() =
          Eigen::Quaterniond(v[4 * key + 3], v[4 * key], v[4 * key + 1], v[4 * key + 2]).toRotationMatrix();
  }
  std::vector<int> parent(joints, -1);
  for (int j = 0; j < joints; ++j)
    for (int c : m.nodes[j].children) parent[c] = j;
  std::vector<Eigen::Isometry3d> world(joints);
  for (int j = 0; j < joints; ++j) world[j] = parent[j] < 0 ? local[j] : world[parent[j]] * local[j];
  return world;
}

TEST(GltfWriter, TheGlbReadsBackWithItsSkinAnimationAndASkinnedMeshThatIsTheModelsPosedBody) {
  ScratchDir dir;
  const testing_export::SyntheticRun run = testing_export::WriteSyntheticRun(dir.Path("run"), {.frames = 10});
  RunExportOptions options;
  options.run_dir = dir.Path("run");
  options.format = ExportFormat::kGlb;
  options.fps = run.fps;
  const std::vector<ExportedFile> files = ExportRun(BuiltinBodyModel(), options);
  ASSERT_EQ(files.size(), 2u);
  const ExportedFile& file = files[1];
  EXPECT_EQ(file.mesh_vertices, BuiltinMarkerBegin());  // the mesh, without the marker vertices
  EXPECT_EQ(file.morph_targets, 0);                     // built-in expressions move only markers
  const tinygltf::Model m = Load(file.path);
  const int J = static_cast<int>(HumanoidJoints().size());
  ASSERT_EQ(m.nodes.size(), static_cast<size_t>(J + 1));
  for (int j = 0; j < J; ++j) EXPECT_EQ(m.nodes[j].name, HumanoidJoints()[j].name);
  ASSERT_EQ(m.skins.size(), 1u);
  EXPECT_EQ(m.skins[0].joints.size(), static_cast<size_t>(J));
  EXPECT_EQ(m.accessors[m.skins[0].inverseBindMatrices].count, static_cast<size_t>(J));
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  for (const char* attribute : {"POSITION", "NORMAL", "JOINTS_0", "WEIGHTS_0"})
    EXPECT_EQ(m.accessors[p.attributes.at(attribute)].count, static_cast<size_t>(file.mesh_vertices)) << attribute;
  EXPECT_EQ(m.accessors[p.indices].count, static_cast<size_t>(3 * BuiltinBodyModel().data().faces.cols()));
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_EQ(m.animations[0].channels.size(), static_cast<size_t>(1 + J));  // root translation, rotations
  const tinygltf::Accessor& times = m.accessors[m.animations[0].samplers[0].input];
  EXPECT_EQ(times.count, 10u);
  EXPECT_NEAR(times.maxValues[0], 9 / 30.0, 1e-6);

  // Linear blend skinning of the file's data at key 4 is the model's posed mesh of that
  // frame's fit (no shape drift, so the mean shape is the fit's), in tcap's world.
  const int key = 4;
  const std::vector<Eigen::Isometry3d> world = NodeWorld(m, key, J);
  const std::vector<float> positions = Floats(m, p.attributes.at("POSITION")),
                           weights = Floats(m, p.attributes.at("WEIGHTS_0")),
                           bind = Floats(m, m.skins[0].inverseBindMatrices);
  const std::vector<uint16_t> joints = Joints(m, p.attributes.at("JOINTS_0"));
  const Eigen::Matrix3Xd expected = BuiltinBodyModel().Pose(run.params[1][key], true).vertices;
  double worst = 0, worst_jaw = 0;  // the jaw follows the head in exports (skinned_mesh.h)
  for (int v = 0; v < file.mesh_vertices; ++v) {
    Eigen::Vector3d skinned = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const int j = joints[4 * v + k];
      const Eigen::Matrix4d inverse_bind = Eigen::Map<const Eigen::Matrix4f>(&bind[16 * j]).cast<double>();
      const Eigen::Vector4d rest(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], 1.0);
      skinned += weights[4 * v + k] * (world[j].matrix() * inverse_bind * rest).head<3>();
    }
    const double error = (BvhFromWorld().transpose() * skinned - expected.col(v)).norm();
    const std::vector<SkinInfluence>& skin = BuiltinBodyModel().data().skin[v];
    const bool jaw =
        std::any_of(skin.begin(), skin.end(), [](const SkinInfluence& s) { return s.joint == smplx::kJaw; });
    (jaw ? worst_jaw : worst) = std::max(jaw ? worst_jaw : worst, error);
  }
  EXPECT_LT(worst, 1e-4) << "m, worst vertex";  // float storage
  EXPECT_LT(worst_jaw, 5e-3) << "m, worst jaw vertex";  // the scene's jaw opening is lost
  std::cout << "GLB skinned mesh vs BodyModel::Pose: worst vertex " << 1000 * worst << " mm, of the jaw "
            << 1000 * worst_jaw << " mm\n";
}

TEST(GltfWriter, ExpressionsThatMoveTheMeshBecomeMorphTargetsWithAnimatedWeights) {
  BodyModelData data = MakeBuiltinBodyModelData();
  data.expression_dirs(3 * 5 + 2, 3) = 0.01;  // expression 3 moves mesh vertex 5 forward
  const BodyModel model(std::move(data));
  const SkinnedMesh mesh = MakeSkinnedMesh(model, Eigen::Matrix<double, 10, 1>::Zero());
  ASSERT_EQ(mesh.morph_targets.size(), 1u);
  EXPECT_EQ(mesh.morph_expression[0], 3);
  EXPECT_DOUBLE_EQ(mesh.morph_targets[0](2, 5), 0.01);

  AnimatedSkeleton s;
  s.fps = 10;
  s.joints = {{"Hips", -1, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero()}};
  for (double e : {0.0, 0.5, 1.0}) {
    SkeletonPose pose;
    pose.world_from_joint = {Eigen::Isometry3d::Identity()};
    pose.expression[3] = e;
    s.frames.push_back(pose);
  }
  SkinnedMesh one_joint = mesh;
  for (VertexInfluences& v : one_joint.influences) v = VertexInfluences{{0, 0, 0, 0}, {1, 0, 0, 0}};
  ScratchDir dir;
  WriteGlb(dir.Path("face.glb"), s, one_joint);
  const tinygltf::Model m = Load(dir.Path("face.glb"));
  ASSERT_EQ(m.meshes[0].primitives[0].targets.size(), 1u);
  const tinygltf::AnimationChannel& last = m.animations[0].channels.back();
  EXPECT_EQ(last.target_path, "weights");
  EXPECT_EQ(last.target_node, 1);  // the mesh node
  const std::vector<float> weights = Floats(m, m.animations[0].samplers[last.sampler].output);
  EXPECT_EQ(weights, (std::vector<float>{0.0f, 0.5f, 1.0f}));
}

}  // namespace
}  // namespace tcap::exporter
