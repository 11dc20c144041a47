#include "orchestration/process/camera_inputs.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace tcap {
namespace {

namespace fs = std::filesystem;

bool IsVideoFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".mp4", ".avi", ".mov", ".mkv", ".m4v", ".webm", ".mts", ".mpg", ".mpeg"})
    if (ext == known) return true;
  return false;
}

CameraInput InputAt(const fs::path& path, int offset) {
  if (fs::is_directory(path)) return {fs::absolute(path).string(), "images", offset};
  if (!fs::exists(path)) throw std::runtime_error("input " + path.string() + " does not exist");
  return {fs::absolute(path).string(), "video", offset};
}

/// The folder's videos and image folders, by stem.
std::map<std::string, fs::path> FolderEntries(const fs::path& folder) {
  std::map<std::string, fs::path> entries;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if ((e.is_regular_file() && IsVideoFile(e.path())) || e.is_directory()) entries[e.path().stem().string()] = e.path();
  return entries;
}

std::string Listing(const std::map<std::string, fs::path>& entries) {
  std::string names;
  for (const auto& [stem, path] : entries) names += (names.empty() ? "" : ", ") + path.filename().string();
  return names.empty() ? "nothing usable" : names;
}

}  // namespace

std::string MatchKey(const std::string& name) {
  std::string key;
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) continue;
    const bool number_start = std::isdigit(c) && (key.empty() || !std::isdigit(static_cast<unsigned char>(key.back())));
    const bool more_digits = i + 1 < name.size() && std::isdigit(static_cast<unsigned char>(name[i + 1]));
    if (number_start && c == '0' && more_digits) continue;  // a leading zero
    key += static_cast<char>(std::tolower(c));
  }
  return key;
}

std::vector<CameraInput> MatchCameraInputs(const std::vector<Camera>& cameras, const std::vector<std::string>& inputs,
                                           const std::vector<int>& offsets, std::ostream& log) {
  if (!offsets.empty() && offsets.size() != cameras.size())
    throw std::runtime_error("--offsets gives " + std::to_string(offsets.size()) + " values for " +
                             std::to_string(cameras.size()) + " cameras: give one per camera, in rig order");
  auto offset = [&](size_t c) { return offsets.empty() ? 0 : offsets[c]; };
  std::vector<CameraInput> matched;
  if (inputs.size() == 1 && fs::is_directory(inputs[0]) && !FolderEntries(inputs[0]).empty() &&
      cameras.size() > 1) {
    const std::map<std::string, fs::path> entries = FolderEntries(inputs[0]);
    for (size_t c = 0; c < cameras.size(); ++c) {
      const std::string& name = cameras[c].name();
      auto it = entries.find(name);
      if (it == entries.end())
        it = std::find_if(entries.begin(), entries.end(),
                          [&](const auto& e) { return MatchKey(e.first) == MatchKey(name); });
      if (it == entries.end())
        throw std::runtime_error("camera " + name + " has no input in " + inputs[0] + " (it holds " +
                                 Listing(entries) + "): name a video or image folder after the camera, or list "
                                 "the inputs in rig order");
      matched.push_back(InputAt(it->second, offset(c)));
    }
  } else {
    if (inputs.size() != cameras.size())
      throw std::runtime_error("give one input per camera (" + std::to_string(cameras.size()) + ", in rig order) or " +
                               "one folder of inputs named after the cameras; got " + std::to_string(inputs.size()));
    for (size_t c = 0; c < cameras.size(); ++c) matched.push_back(InputAt(inputs[c], offset(c)));
  }
  for (size_t c = 0; c < cameras.size(); ++c)
    log << "  " << cameras[c].name() << " <- " << matched[c].path
        << (matched[c].offset ? " (from frame " + std::to_string(matched[c].offset) + ")" : "") << "\n";
  return matched;
}

}  // namespace tcap
