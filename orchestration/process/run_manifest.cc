#include "orchestration/process/run_manifest.h"

#include <filesystem>
#include <fstream>

#include "common/io/io_error.h"
#include "common/io/json_util.h"

namespace tcap {
namespace {

using nlohmann::json;

const json& Field(const json& object, const char* key, const std::string& path, const std::string& where) {
  if (!object.is_object() || !object.contains(key))
    throw IoError(path + ": " + where + ": missing field \"" + key + "\" (write the file with tcap process)");
  return object.at(key);
}

std::string Text(const json& object, const char* key, const std::string& path, const std::string& where) {
  const json& value = Field(object, key, path, where);
  if (!value.is_string())
    throw IoError(path + ": " + where + ": field \"" + key + "\" must be a string, found " + detail::JsonPreview(value));
  return value.get<std::string>();
}

int Integer(const json& object, const char* key, const std::string& path, const std::string& where) {
  return static_cast<int>(detail::ReadInteger(Field(object, key, path, where), path, where + "." + key));
}

RunCameraInput ReadCamera(const json& entry, const std::string& path, const std::string& where) {
  RunCameraInput camera;
  camera.name = Text(entry, "name", path, where);
  camera.input = Text(entry, "input", path, where);
  camera.kind = Text(entry, "kind", path, where);
  camera.offset = Integer(entry, "offset", path, where);
  if (camera.offset < 0) throw IoError(path + ": " + where + ".offset must be >= 0");
  camera.frame_width = Integer(entry, "frame_width", path, where);
  camera.frame_height = Integer(entry, "frame_height", path, where);
  camera.size_rule = Text(entry, "size_rule", path, where);
  return camera;
}

}  // namespace

std::string RunManifestPath(const std::string& run_dir) { return (std::filesystem::path(run_dir) / "inputs.json").string(); }

void WriteRunManifest(const std::string& path, const RunManifest& manifest) {
  json cameras = json::array();
  for (const RunCameraInput& c : manifest.cameras)
    cameras.push_back({{"name", c.name},
                       {"input", c.input},
                       {"kind", c.kind},
                       {"offset", c.offset},
                       {"frame_width", c.frame_width},
                       {"frame_height", c.frame_height},
                       {"size_rule", c.size_rule}});
  const json document = {{"calibration", manifest.calibration},
                         {"fps", manifest.fps},
                         {"first_frame", manifest.first_frame},
                         {"frames", manifest.frames},
                         {"cameras", cameras}};
  const std::filesystem::path file(path);
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(path);
  out << document.dump(2) << "\n";
  if (!out) throw IoError(path + ": cannot write the run manifest");
}

RunManifest ReadRunManifest(const std::string& path) {
  const json document = detail::LoadJsonFile(path);
  RunManifest manifest;
  manifest.calibration = Text(document, "calibration", path, "manifest");
  manifest.fps = detail::ReadNumber(Field(document, "fps", path, "manifest"), path, "fps");
  manifest.first_frame = Integer(document, "first_frame", path, "manifest");
  manifest.frames = Integer(document, "frames", path, "manifest");
  const json& cameras = Field(document, "cameras", path, "manifest");
  if (!cameras.is_array()) throw IoError(path + ": field \"cameras\" must be a list, found " + detail::JsonPreview(cameras));
  for (size_t i = 0; i < cameras.size(); ++i)
    manifest.cameras.push_back(ReadCamera(cameras[i], path, "cameras[" + std::to_string(i) + "]"));
  return manifest;
}

}  // namespace tcap
