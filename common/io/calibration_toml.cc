#include "common/io/calibration_toml.h"

// toml++ is used header-only, so the binaries need no libtomlplusplus at run time; charconv
// floats are written in their shortest exact form.
#define TOML_HEADER_ONLY 1
#define TOML_FLOAT_CHARCONV 1
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/geometry/rotation.h"
#include "common/io/camera_ranges.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;

std::string TypeName(const toml::node& node) {
  std::ostringstream s;
  s << node.type();
  return s.str();
}

// One camera table, with the words that name it (file, line, table) in error messages.
class CameraTable {
 public:
  CameraTable(const std::string& path, const std::string& key, const toml::table& table)
      : path_(path), key_(key), table_(table) {}

  [[noreturn]] void Fail(const toml::node* at, const std::string& what) const {
    const toml::source_position pos = (at ? at : &table_)->source().begin;
    const std::string line = pos ? ":" + std::to_string(pos.line) : "";
    throw IoError(path_ + line + ": camera table [" + key_ + "]: " + what);
  }

  // The field `key`, or null when absent and optional.
  const toml::node* Field(const char* key, bool required, const std::string& meaning) const {
    const toml::node* node = table_.get(key);
    if (!node && required) Fail(nullptr, std::string("missing field \"") + key + "\" (" + meaning + ")");
    return node;
  }

  // A flat array of finite numbers with one of `sizes` entries.
  std::vector<double> Numbers(const toml::node& node, const std::string& field, const std::vector<size_t>& sizes,
                              const std::string& meaning) const {
    std::string want;
    for (size_t n : sizes) want += (want.empty() ? "" : " or ") + std::to_string(n);
    const toml::array* array = node.as_array();
    if (!array || std::find(sizes.begin(), sizes.end(), array->size()) == sizes.end()) {
      Fail(&node, "field \"" + field + "\": expected an array of " + want + " numbers (" + meaning + "), found " +
                      (array ? std::to_string(array->size()) + " entries" : "a " + TypeName(node)));
    }
    std::vector<double> out;
    for (const toml::node& entry : *array) {
      const std::optional<double> v = entry.is_number() ? entry.value<double>() : std::nullopt;
      if (!v || !std::isfinite(*v)) {
        Fail(&entry, "field \"" + field + "\"[" + std::to_string(out.size()) + "]: expected a finite number (" +
                         meaning + "), found a " + TypeName(entry));
      }
      out.push_back(*v);
    }
    return out;
  }

  std::vector<double> Numbers(const char* key, const std::vector<size_t>& sizes, const std::string& meaning) const {
    return Numbers(*Field(key, true, meaning), key, sizes, meaning);
  }

  Eigen::Matrix3d Matrix() const {
    const std::string meaning = "3 rows [fx, 0, cx], [0, fy, cy], [0, 0, 1] in pixels";
    const toml::node& node = *Field("matrix", true, meaning);
    const toml::array* rows = node.as_array();
    if (!rows || rows->size() != 3) {
      Fail(&node, "field \"matrix\": expected " + meaning + ", found " +
                      (rows ? std::to_string(rows->size()) + " rows" : "a " + TypeName(node)));
    }
    Eigen::Matrix3d K;
    for (int r = 0; r < 3; ++r) {
      const std::vector<double> row = Numbers(*rows->get(r), "matrix[" + std::to_string(r) + "]", {3}, meaning);
      for (int c = 0; c < 3; ++c) K(r, c) = row[c];
    }
    return K;
  }

  std::pair<int, int> Size() const {
    const std::vector<double> size = Numbers("size", {2}, "[width, height] in pixels");
    for (double v : size) {
      if (v != std::floor(v) || v <= 0 || v > 1e6) {
        Fail(Field("size", true, ""), "field \"size\": image size must be positive whole pixels");
      }
    }
    return {static_cast<int>(size[0]), static_cast<int>(size[1])};
  }

  std::string Name() const {
    const toml::node* node = Field("name", false, "");
    if (!node) return key_;
    const std::optional<std::string> name = node->value<std::string>();
    if (!node->is_string() || name->empty()) Fail(node, "field \"name\": expected a non-empty string");
    return *name;
  }

  void RefuseFisheye() const {
    const toml::node* node = Field("fisheye", false, "");
    if (!node) return;
    if (!node->is_boolean()) Fail(node, "field \"fisheye\": expected true or false, found a " + TypeName(*node));
    if (node->value<bool>().value()) {
      Fail(node, "field \"fisheye\" is true: tcap's cameras use the OpenCV pinhole model (k1 k2 p1 p2 [k3]) and "
                 "have no fisheye model; calibrate this camera with the standard model");
    }
  }

  const toml::table& table() const { return table_; }

 private:
  const std::string& path_;
  std::string key_;
  const toml::table& table_;
};

Camera ParseCamera(const CameraTable& cam) {
  cam.RefuseFisheye();
  const std::string name = cam.Name();
  const Eigen::Matrix3d K = cam.Matrix();
  const auto [w, h] = cam.Size();
  std::vector<double> dist = cam.Numbers("distortions", {4, 5, 8}, "OpenCV k1, k2, p1, p2[, k3[, k4, k5, k6]]");
  if (std::all_of(dist.begin(), dist.end(), [](double v) { return v == 0.0; })) dist.clear();
  const std::vector<double> r = cam.Numbers("rotation", {3}, "Rodrigues vector of the world-to-camera rotation");
  const std::vector<double> t = cam.Numbers("translation", {3}, "world-to-camera translation, metres");
  Eigen::Matrix<double, 3, 4> rt;
  rt << AxisAngleToMatrix(Eigen::Vector3d(r[0], r[1], r[2])), Eigen::Vector3d(t[0], t[1], t[2]);
  try {
    return Camera(name, K, rt, w, h, std::move(dist));
  } catch (const std::invalid_argument& e) {
    cam.Fail(nullptr, e.what());
  }
}

// Refuses a byte >= 0x80 outside strings and comments, where TOML allows none. toml++ 3.3
// reaches __builtin_unreachable classifying such a character as whitespace (found by
// tests/fuzz), so it must never see one there.
void RequireAsciiOutsideStrings(const std::string& text, const std::string& path) {
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      // A string, one-line or multi-line (three quotes); only basic strings have escapes.
      const std::string close(text.compare(i, 3, std::string(3, c)) == 0 ? 3 : 1, c);
      for (i += close.size(); i < text.size() && text.compare(i, close.size(), close) != 0; ++i) {
        if (close.size() == 1 && text[i] == '\n') break;  // unterminated: the parser reports it
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\' && i + 1 < text.size() && text[i + 1] != '\n') ++i;
      }
      if (i < text.size() && text[i] == '\n') --i;  // the loop counts this line break
      else i += close.size() - 1;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      throw IoError(path + ":" + std::to_string(line) +
                    ": not valid TOML: a non-ASCII character outside a string or comment");
    }
  }
}

toml::table Parse(const std::string& path) {
  detail::RequireRegularFile(path, detail::kMaxCalibrationFileBytes, "calibration file");
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  RequireAsciiOutsideStrings(text, path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const toml::source_position pos = e.source().begin;
    throw IoError(path + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) +
                  ": not valid TOML: " + std::string(e.description()));
  }
}

template <typename Vector>
toml::array Array(const Vector& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

toml::table CameraTableOf(const Camera& c) {
  toml::array matrix;
  for (int r = 0; r < 3; ++r) matrix.push_back(Array(c.K().row(r)));
  std::vector<double> dist = c.distortion();
  if (dist.empty()) dist.assign(4, 0.0);
  if (dist.size() == 5 && dist[4] == 0.0) dist.resize(4);
  return toml::table{{"name", c.name()},
                     {"size", toml::array{c.width(), c.height()}},
                     {"matrix", std::move(matrix)},
                     {"distortions", Array(dist)},
                     {"rotation", Array(MatrixToAxisAngle(c.R()))},
                     {"translation", Array(c.t())},
                     {"fisheye", false}};
}

}  // namespace

std::vector<Camera> LoadCalibrationToml(const std::string& path) {
  const toml::table doc = Parse(path);
  std::vector<Camera> cameras;
  std::set<std::string> names;
  for (const auto& [key, node] : doc) {
    if (key.str() == "metadata" || !node.is_table()) continue;
    const CameraTable cam(path, std::string(key.str()), *node.as_table());
    cameras.push_back(ParseCamera(cam));
    if (!names.insert(cameras.back().name()).second) {
      cam.Fail(nullptr, "camera name \"" + cameras.back().name() + "\" is used by two tables");
    }
  }
  if (cameras.empty()) throw IoError(path + ": no camera tables (expected one [table] per camera besides [metadata])");
  CheckCalibrationRanges(cameras, path);
  detail::SortByName(&cameras);
  return cameras;
}

void SaveCalibrationToml(const std::string& path, const std::vector<Camera>& cameras) {
  toml::table doc;
  for (const Camera& c : cameras) {
    if (c.name() == "metadata") throw IoError(path + ": a camera named \"metadata\" would clash with the [metadata] table");
    if (!doc.insert(c.name(), CameraTableOf(c)).second) {
      throw IoError(path + ": two cameras are named \"" + c.name() + "\" (TOML tables need distinct names)");
    }
  }
  doc.insert("metadata", toml::table{{"adjusted", false}, {"error", 0.0}});
  detail::CreateParentFolder(path);
  std::ofstream out(path, std::ios::binary);
  out << doc << "\n";
  out.close();
  if (!out) throw IoError(path + ": cannot write the file");
}

}  // namespace tcap
