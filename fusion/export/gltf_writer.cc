#include "fusion/export/gltf_writer.h"

#include <tiny_gltf.h>

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "fusion/export/bvh_writer.h"
#include "fusion/export/text_file.h"

namespace tcap::exporter {
namespace {

/// tinygltf's model with one buffer that accessors are appended to.
class GltfBuilder {
 public:
  GltfBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "tcap export";
    model_.buffers.emplace_back();
  }

  /// Appends `values` (float, or uint16/uint32 for indices and joints) as an accessor of
  /// `count` elements of `type` (TINYGLTF_TYPE_*); `bounds` adds min and max per component
  /// (which glTF requires of POSITION and of animation times). Returns its index.
  template <typename T>
  int Add(const std::vector<T>& values, int component_type, int type, bool bounds = false, int target = 0) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);  // every view 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    a.componentType = component_type;
    a.type = type;
    const int components = tinygltf::GetNumComponentsInType(type);
    a.count = values.size() / components;
    if (bounds) {
      a.minValues.assign(components, 1e300);
      a.maxValues.assign(components, -1e300);
      for (size_t i = 0; i < values.size(); ++i) {
        a.minValues[i % components] = std::min<double>(a.minValues[i % components], values[i]);
        a.maxValues[i % components] = std::max<double>(a.maxValues[i % components], values[i]);
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }
  int AddFloats(const std::vector<float>& v, int type, bool bounds = false, int target = 0) {
    return Add(v, TINYGLTF_COMPONENT_TYPE_FLOAT, type, bounds, target);
  }

  tinygltf::Model& model() { return model_; }

 private:
  tinygltf::Model model_;
};

void Append(const Eigen::Vector3d& v, std::vector<float>* out) {
  for (int k = 0; k < 3; ++k) out->push_back(static_cast<float>(v[k]));
}

/// Smooth vertex normals: area-weighted sums of the adjacent faces' normals.
Eigen::Matrix3Xd VertexNormals(const SkinnedMesh& mesh) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, mesh.vertex_count());
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)), b = mesh.vertices.col(mesh.faces(1, f)),
                          c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) normals.col(mesh.faces(k, f)) += n;
  }
  for (int v = 0; v < normals.cols(); ++v) {
    const double length = normals.col(v).norm();
    normals.col(v) = length > 0 ? Eigen::Vector3d(normals.col(v) / length) : Eigen::Vector3d::UnitY();
  }
  return normals;
}

/// The mesh primitive: positions, normals, skinning, indices and morph targets.
tinygltf::Primitive MeshPrimitive(const SkinnedMesh& mesh, GltfBuilder* b) {
  std::vector<float> positions, normals, weights;
  std::vector<uint16_t> joints;
  const Eigen::Matrix3Xd vertex_normals = VertexNormals(mesh);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    Append(mesh.vertices.col(v), &positions);
    Append(vertex_normals.col(v), &normals);
    for (int k = 0; k < 4; ++k) {
      joints.push_back(static_cast<uint16_t>(mesh.influences[v].joints[k]));
      weights.push_back(static_cast<float>(mesh.influences[v].weights[k]));
    }
  }
  std::vector<uint32_t> indices(mesh.faces.data(), mesh.faces.data() + mesh.faces.size());
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = b->AddFloats(positions, TINYGLTF_TYPE_VEC3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["NORMAL"] = b->AddFloats(normals, TINYGLTF_TYPE_VEC3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["JOINTS_0"] = b->Add(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, false,
                                    TINYGLTF_TARGET_ARRAY_BUFFER);
  p.attributes["WEIGHTS_0"] = b->AddFloats(weights, TINYGLTF_TYPE_VEC4, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  p.indices = b->Add(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, false,
                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  for (const Eigen::Matrix3Xd& target : mesh.morph_targets) {
    std::vector<float> delta;
    for (int v = 0; v < target.cols(); ++v) Append(target.col(v), &delta);
    p.targets.push_back({{"POSITION", b->AddFloats(delta, TINYGLTF_TYPE_VEC3, true, TINYGLTF_TARGET_ARRAY_BUFFER)}});
  }
  return p;
}

/// The joint nodes at rest (nodes 0..J-1) and the skin's inverse bind matrices.
int AddJoints(const AnimatedSkeleton& s, GltfBuilder* b) {
  tinygltf::Model& m = b->model();
  std::vector<Eigen::Vector3d> rest(s.joints.size());  // rest positions, model frame = glTF frame at rest
  std::vector<float> inverse_bind;
  for (int j = 0; j < s.joint_count(); ++j) {
    const SkeletonJoint& joint = s.joints[j];
    rest[j] = joint.rest_offset + (joint.parent >= 0 ? rest[joint.parent] : Eigen::Vector3d::Zero());
    tinygltf::Node node;
    node.name = joint.name;
    node.translation = {joint.rest_offset.x(), joint.rest_offset.y(), joint.rest_offset.z()};
    m.nodes.push_back(node);
    if (joint.parent >= 0) m.nodes[joint.parent].children.push_back(j);
    Eigen::Matrix4f bind_inverse = Eigen::Matrix4f::Identity();  // column-major, as glTF's MAT4
    bind_inverse.topRightCorner<3, 1>() = -rest[j].cast<float>();
    inverse_bind.insert(inverse_bind.end(), bind_inverse.data(), bind_inverse.data() + 16);
  }
  return b->AddFloats(inverse_bind, TINYGLTF_TYPE_MAT4);
}

/// A LINEAR sampler from `times` to `values` and its channel on `node`'s `path`.
void AddChannel(int times, const std::vector<float>& values, int type, int node, const std::string& path,
                GltfBuilder* b, tinygltf::Animation* animation) {
  tinygltf::AnimationSampler sampler;
  sampler.input = times;
  sampler.output = b->AddFloats(values, type);
  sampler.interpolation = "LINEAR";
  animation->samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation->samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation->channels.push_back(channel);
}

/// The animation: root translation, every joint's local rotation, the morph weights.
tinygltf::Animation MakeAnimation(const AnimatedSkeleton& s, const SkinnedMesh& mesh, int mesh_node, GltfBuilder* b) {
  tinygltf::Animation animation;
  animation.name = "person_" + std::to_string(s.person_id);
  std::vector<float> times;
  for (int f = 0; f < s.frame_count(); ++f) times.push_back(static_cast<float>(f / s.fps));
  const int time_accessor = b->AddFloats(times, TINYGLTF_TYPE_SCALAR, true);
  const Eigen::Matrix3d gltf_from_world = BvhFromWorld();
  std::vector<float> root;
  for (const SkeletonPose& pose : s.frames) Append(gltf_from_world * pose.world_from_joint[0].translation(), &root);
  AddChannel(time_accessor, root, TINYGLTF_TYPE_VEC3, 0, "translation", b, &animation);
  for (int j = 0; j < s.joint_count(); ++j) {
    std::vector<float> rotations;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (const SkeletonPose& pose : s.frames) {
      const Eigen::Matrix3d world = pose.world_from_joint[j].linear();
      const Eigen::Matrix3d parent = j == 0 ? gltf_from_world.transpose()
                                            : Eigen::Matrix3d(pose.world_from_joint[s.joints[j].parent].linear());
      Eigen::Quaterniond q(parent.transpose() * world);
      if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
      previous = q;
      for (double c : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(c));
    }
    AddChannel(time_accessor, rotations, TINYGLTF_TYPE_VEC4, j, "rotation", b, &animation);
  }
  if (!mesh.morph_targets.empty()) {
    std::vector<float> weights;
    for (const SkeletonPose& pose : s.frames)
      for (int e : mesh.morph_expression) weights.push_back(static_cast<float>(pose.expression[e]));
    AddChannel(time_accessor, weights, TINYGLTF_TYPE_SCALAR, mesh_node, "weights", b, &animation);
  }
  return animation;
}

}  // namespace

std::string GlbBytes(const AnimatedSkeleton& s, const SkinnedMesh& mesh) {
  CheckAnimatedSkeleton(s);
  for (const VertexInfluences& v : mesh.influences)
    for (int j : v.joints)
      if (j < 0 || j >= s.joint_count())
        throw std::invalid_argument("GlbBytes: a mesh vertex follows joint " + std::to_string(j) + " of " +
                                    std::to_string(s.joint_count()));
  GltfBuilder b;
  tinygltf::Model& m = b.model();
  tinygltf::Skin skin;
  skin.name = "person_" + std::to_string(s.person_id) + "_skeleton";
  skin.inverseBindMatrices = AddJoints(s, &b);
  skin.skeleton = 0;
  for (int j = 0; j < s.joint_count(); ++j) skin.joints.push_back(j);
  m.skins.push_back(skin);
  tinygltf::Mesh body;
  body.name = "body";
  body.primitives.push_back(MeshPrimitive(mesh, &b));
  body.weights.assign(mesh.morph_targets.size(), 0.0);
  if (!mesh.morph_targets.empty()) {  // names by the convention Blender, three.js and Unity's importers read
    tinygltf::Value::Array names;
    for (int e : mesh.morph_expression) names.emplace_back("expression_" + std::to_string(e));
    body.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
  }
  m.meshes.push_back(body);
  tinygltf::Node mesh_node;
  mesh_node.name = "person_" + std::to_string(s.person_id);
  mesh_node.mesh = 0;
  mesh_node.skin = 0;
  m.nodes.push_back(mesh_node);
  const int mesh_index = static_cast<int>(m.nodes.size()) - 1;
  m.animations.push_back(MakeAnimation(s, mesh, mesh_index, &b));
  m.buffers[0].data.resize((m.buffers[0].data.size() + 3) / 4 * 4, 0);
  tinygltf::Scene scene;
  scene.nodes = {0, mesh_index};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&m, bytes, false, true))
    throw std::runtime_error("GlbBytes: tinygltf could not write the model");
  return bytes.str();
}

void WriteGlb(const std::string& path, const AnimatedSkeleton& skeleton, const SkinnedMesh& mesh) {
  WriteTextFile(path, GlbBytes(skeleton, mesh));
}

}  // namespace tcap::exporter
