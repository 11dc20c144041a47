#include "fusion/export/fbx_writer.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <memory>

#include "common/io/io_error.h"
#include "fusion/export/fbx_fixup.h"
#include "fusion/export/gltf_writer.h"
#include "fusion/export/text_file.h"

namespace tcap::exporter {
namespace {

/// Key times in seconds: Assimp's glTF importer keys in milliseconds (1000 ticks per
/// second) and 5.2's FBX exporter takes ticks for seconds.
void KeysInSeconds(aiScene* scene) {
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    aiAnimation* animation = scene->mAnimations[a];
    const double per_second = animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 1.0;
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      aiNodeAnim* channel = animation->mChannels[c];
      for (unsigned k = 0; k < channel->mNumPositionKeys; ++k) channel->mPositionKeys[k].mTime /= per_second;
      for (unsigned k = 0; k < channel->mNumRotationKeys; ++k) channel->mRotationKeys[k].mTime /= per_second;
      for (unsigned k = 0; k < channel->mNumScalingKeys; ++k) channel->mScalingKeys[k].mTime /= per_second;
    }
    animation->mDuration /= per_second;
    animation->mTicksPerSecond = 1.0;
  }
}

}  // namespace

void WriteFbx(const std::string& path, const AnimatedSkeleton& skeleton, const SkinnedMesh& mesh) {
  SkinnedMesh without_targets = mesh;  // see fbx_writer.h: Assimp 5.2's blend shapes break the file
  without_targets.morph_targets.clear();
  without_targets.morph_expression.clear();
  const std::string glb = GlbBytes(skeleton, without_targets);
  Assimp::Importer importer;
  // No post-processing: the scene is taken as tcap wrote it (no re-triangulation, no
  // merged or split vertices, which would reorder the skin weights).
  if (importer.ReadFileFromMemory(glb.data(), glb.size(), 0, "glb") == nullptr)
    throw IoError(path + ": Assimp could not read the glTF it converts to FBX: " + importer.GetErrorString());
  const std::unique_ptr<aiScene> scene(importer.GetOrphanedScene());
  KeysInSeconds(scene.get());
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "fbx");
  if (blob == nullptr) throw IoError(path + ": Assimp could not write the FBX: " + exporter.GetErrorString());
  const std::string fbx(static_cast<const char*>(blob->data), blob->size);
  WriteTextFile(path, FixAssimpFbx(fbx, {skeleton.fps, (skeleton.frame_count() - 1) / skeleton.fps}));
}

}  // namespace tcap::exporter
