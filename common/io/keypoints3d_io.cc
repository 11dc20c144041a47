#include "common/io/keypoints3d_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <set>

#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "common/io/json_util.h"

namespace tcap {
namespace fs = std::filesystem;

void WriteKeypoints3D(const std::string& path, const std::vector<Skeleton3D>& skeletons) {
  // Formatted by hand rather than through nlohmann so values get a fixed 6 decimals
  // instead of 17 significant digits: smaller files that diff cleanly.
  std::string text = "[";
  for (size_t p = 0; p < skeletons.size(); ++p) {
    const Skeleton3D& s = skeletons[p];
    text += p == 0 ? "\n" : ",\n";
    text += fmt::format("  {{\"id\": {}, \"keypoints3d\": [", s.id);
    for (Eigen::Index j = 0; j < s.joints.cols(); ++j) {
      if (!s.joints.col(j).allFinite()) {
        throw IoError(fmt::format("{}: skeleton {} (id {}), joint {}: non-finite value; JSON cannot hold NaN or inf", path,
                                  p, s.id, j));
      }
      text += fmt::format("{}\n    [{:.6f}, {:.6f}, {:.6f}, {:.6f}]", j == 0 ? "" : ",", s.joints(0, j), s.joints(1, j),
                          s.joints(2, j), s.joints(3, j));
    }
    text += "\n  ]}";
  }
  text += "\n]\n";
  detail::CreateParentFolder(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(path + ": cannot open the file for writing");
  out << text;
  out.close();
  if (!out) throw IoError(path + ": write error (disk full?)");
}

std::vector<Skeleton3D> ReadKeypoints3D(const std::string& path) {
  const nlohmann::json doc = detail::LoadJsonFile(path);
  if (!doc.is_array()) throw IoError(path + ": expected a JSON list of {\"id\", \"keypoints3d\"} objects, found " + detail::JsonPreview(doc));
  std::vector<Skeleton3D> out;
  out.reserve(doc.size());
  std::set<int> ids;
  for (size_t p = 0; p < doc.size(); ++p) {
    // fmt rather than "[" + to_string: GCC 12 gives a false -Wrestrict on the latter.
    const std::string where = fmt::format("[{}]", p);
    const nlohmann::json& person = doc[p];
    if (!person.is_object()) throw IoError(path + ": " + where + ": expected an object, found " + detail::JsonPreview(person));
    const auto id_it = person.find("id");
    if (id_it == person.end()) throw IoError(path + ": " + where + ": missing field \"id\" (the person's integer track id)");
    const long long id = detail::ReadInteger(*id_it, path, where + ".id");
    if (id < -1 || id > 1'000'000'000) throw IoError(path + ": " + where + ".id: " + std::to_string(id) + " is out of range");
    if (!ids.insert(static_cast<int>(id)).second) throw IoError(path + ": " + where + ".id: id " + std::to_string(id) + " is used twice");
    const auto kp_it = person.find("keypoints3d");
    if (kp_it == person.end()) throw IoError(path + ": " + where + ": missing field \"keypoints3d\" (one [x, y, z, c] per joint)");
    const std::string field = where + ".keypoints3d";
    if (!kp_it->is_array() || kp_it->empty()) {
      throw IoError(path + ": " + field + ": expected a non-empty list of [x, y, z, c] rows, found " + detail::JsonPreview(*kp_it));
    }
    Skeleton3D s;
    s.id = static_cast<int>(id);
    s.joints.resize(4, static_cast<Eigen::Index>(kp_it->size()));
    size_t row_size = 0;
    for (size_t j = 0; j < kp_it->size(); ++j) {
      const std::string row_where = field + "[" + std::to_string(j) + "]";
      const std::vector<double> row = detail::ReadNumberArray((*kp_it)[j], path, row_where, {4, 3}, "x, y, z, confidence");
      if (j == 0) row_size = row.size();
      if (row.size() != row_size) {
        throw IoError(path + ": " + row_where + ": expected " + std::to_string(row_size) + " values like the rows before it, found " +
                      std::to_string(row.size()));
      }
      s.joints.col(static_cast<Eigen::Index>(j)) << row[0], row[1], row[2], row.size() == 4 ? row[3] : 1.0;
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::string Keypoints3DFileName(int frame) {
  if (frame < 0) throw IoError("keypoints3d file name: frame " + std::to_string(frame) + " is negative");
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d.json", frame);
  return buf;
}

std::vector<std::vector<Skeleton3D>> ReadKeypoints3DFolder(const std::string& dir, int frame_count) {
  if (!fs::is_directory(dir)) throw IoError(dir + ": keypoints3d folder not found");
  if (frame_count < -1) throw IoError(dir + ": frame count " + std::to_string(frame_count) + " is invalid (use -1 for all)");
  std::vector<std::vector<Skeleton3D>> frames;
  for (int f = 0; frame_count < 0 || f < frame_count; ++f) {
    const fs::path file = fs::path(dir) / Keypoints3DFileName(f);
    if (!fs::exists(file)) {
      if (frame_count < 0) break;
      throw IoError(file.string() + ": file not found (expected " + std::to_string(frame_count) + " frames, found " +
                    std::to_string(f) + ")");
    }
    frames.push_back(ReadKeypoints3D(file.string()));
  }
  return frames;
}

}  // namespace tcap
