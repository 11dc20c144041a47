#include "common/io/calibration_io.h"

#include <opencv2/core.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "common/geometry/rotation.h"
#include "common/io/calibration_qualisys.h"
#include "common/io/camera_ranges.h"
#include "common/io/calibration_toml.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "common/io/json_util.h"
#include "common/io/opencv_storage_tree.h"

namespace tcap {
namespace {

namespace fs = std::filesystem;
using Matrix34d = Eigen::Matrix<double, 3, 4>;

// Builds the camera, turning the constructor's std::invalid_argument (which already names
// the camera and the field) into an IoError that also names the file.
Camera MakeCamera(const std::string& path, const std::string& name, const Eigen::Matrix3d& K, const Matrix34d& rt,
                  int w, int h, std::vector<double> dist) {
  try {
    return Camera(name, K, rt, w, h, std::move(dist));
  } catch (const std::invalid_argument& e) {
    throw IoError(path + ": " + e.what());
  }
}

int ReadImageDimension(const nlohmann::json& v, const std::string& path, const std::string& where) {
  const long long n = detail::ReadInteger(v, path, where);
  if (n <= 0 || n > 1'000'000) throw IoError(path + ": " + where + ": image size must be a positive pixel count, found " + std::to_string(n));
  return static_cast<int>(n);
}

Camera ParseCamera4DA(const std::string& path, const std::string& name, const nlohmann::json& cam) {
  const std::string where = "camera \"" + name + "\"";
  if (!cam.is_object()) throw IoError(path + ": " + where + ": expected an object, found " + detail::JsonPreview(cam));
  auto field = [&](const char* key, const std::string& meaning) -> const nlohmann::json& {
    const auto it = cam.find(key);
    if (it == cam.end()) throw IoError(path + ": " + where + ": missing field \"" + key + "\" (" + meaning + ")");
    return *it;
  };
  auto numbers = [&](const char* key, const std::vector<size_t>& sizes, const std::string& meaning) {
    return detail::ReadNumberArray(field(key, meaning), path, where + ": field \"" + key + "\"", sizes, meaning);
  };
  const std::vector<double> k = numbers("K", {9}, "row-major 3x3 intrinsics in pixels");
  const Eigen::Matrix3d K = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(k.data());
  Matrix34d rt;
  if (cam.contains("RT") || !cam.contains("R")) {
    const std::vector<double> v = numbers("RT", {12}, "row-major 3x4 [R|t], world to camera, metres; or give \"R\" and \"T\"");
    rt = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(v.data());
  } else {
    const std::vector<double> r = numbers("R", {3, 9}, "Rodrigues 3-vector or row-major 3x3 rotation, world to camera");
    const std::vector<double> t = numbers("T", {3}, "translation, world to camera, metres");
    rt.leftCols<3>() = r.size() == 3 ? AxisAngleToMatrix(Eigen::Vector3d(r[0], r[1], r[2]))
                                     : Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data()));
    rt.col(3) = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  const nlohmann::json& size = field("imgSize", "[width, height] in pixels");
  if (!size.is_array() || size.size() != 2) {
    throw IoError(path + ": " + where + ": field \"imgSize\": expected [width, height], found " + detail::JsonPreview(size));
  }
  const int w = ReadImageDimension(size[0], path, where + ": field \"imgSize\"[0] (width)");
  const int h = ReadImageDimension(size[1], path, where + ": field \"imgSize\"[1] (height)");
  std::vector<double> dist;
  if (cam.contains("distCoeff")) dist = numbers("distCoeff", {4, 5, 8}, "OpenCV distortion k1, k2, p1, p2[, k3[, k4, k5, k6]]");
  return MakeCamera(path, name, K, rt, w, h, std::move(dist));
}

// --- OpenCV FileStorage (EasyMocap) ---------------------------------------------------

// The intri/extri partner of an EasyMocap file, or empty when the name is neither.
fs::path PartnerFile(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string lower = detail::Lowercase(name);
  std::string partner;
  if (lower.rfind("intri", 0) == 0) partner = "extri" + name.substr(5);
  else if (lower.rfind("extri", 0) == 0) partner = "intri" + name.substr(5);
  else return {};
  return p.parent_path() / partner;
}

// A plain (unquoted) scalar read as a number, or false.
bool ReadNumber(const YAML::Node& n, double* value) {
  if (!n.IsScalar() || detail::IsQuotedScalar(n)) return false;
  try {
    *value = n.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

// The key lookup over one or two FileStorage files, with error messages naming both.
class OpenCvSource {
 public:
  explicit OpenCvSource(const std::string& path) : path_(path), primary_(detail::LoadOpenCvStorageTree(path)) {
    const fs::path partner = PartnerFile(path);
    if (!partner.empty() && fs::exists(partner)) {
      partner_path_ = partner.string();
      partner_ = detail::LoadOpenCvStorageTree(partner_path_);
    }
    files_ = partner_path_.empty() ? path_ : path_ + " and " + partner_path_;
  }

  const std::string& path() const { return path_; }

  // The node of `key`, or an undefined one; a key with no value ("dist_1:") counts as absent.
  // The trees are const: yaml-cpp's operator[] on a mutable map would insert the key.
  YAML::Node Find(const std::string& key) const {
    const YAML::Node n = primary_[key];
    if (n.IsDefined() && !n.IsNull()) return n;
    return partner_.IsMap() ? partner_[key] : YAML::Node(YAML::NodeType::Undefined);
  }
  static bool Present(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

  [[noreturn]] void Fail(const std::string& what) const { throw IoError(path_ + ": " + what); }
  [[noreturn]] void Missing(const std::string& key, const std::string& meaning) const {
    Fail("missing key \"" + key + "\" (" + meaning + "; looked in " + files_ + ")");
  }

  // Reads an opencv-matrix node (rows, cols, dt, data), checking the shape (one of `shapes`,
  // rows x cols) and finiteness.
  Eigen::MatrixXd Matrix(const std::string& key, const std::vector<std::pair<int, int>>& shapes, const std::string& meaning) const {
    const YAML::Node n = Find(key);
    if (!Present(n)) Missing(key, meaning);
    if (!n.IsMap()) Fail("key \"" + key + "\": expected an opencv-matrix (" + meaning + ")");
    const std::string where = "key \"" + key + "\": ";
    double rows = 0, cols = 0;
    const auto small = [](double v) { return v == std::floor(v) && v >= 1 && v <= 16; };
    if (!ReadNumber(n["rows"], &rows) || !ReadNumber(n["cols"], &cols) || !small(rows) || !small(cols))
      Fail(where + "\"rows\" and \"cols\" must be integers in 1..16 (" + meaning + ")");
    const YAML::Node dt = n["dt"];
    if (!dt.IsScalar() || dt.Scalar().size() != 1 || std::string("ucwsifd").find(dt.Scalar()) == std::string::npos)
      Fail(where + "\"dt\" must be one of u, c, w, s, i, f, d (a single-channel matrix)");
    const YAML::Node data = n["data"];
    const size_t count = static_cast<size_t>(rows * cols);
    if (!data.IsSequence() || data.size() != count)
      Fail(where + "\"data\" must be a sequence of rows x cols = " + std::to_string(count) + " numbers");
    Eigen::MatrixXd m(static_cast<int>(rows), static_cast<int>(cols));
    for (size_t k = 0; k < count; ++k) {
      const std::string entry = "(" + std::to_string(k / m.cols()) + ", " + std::to_string(k % m.cols()) + ")";
      double v = 0;
      if (!ReadNumber(data[k], &v)) Fail(where + "entry " + entry + " is not a number");
      if (!std::isfinite(v)) Fail(where + "entry " + entry + " is not finite");
      m(static_cast<int>(k / m.cols()), static_cast<int>(k % m.cols())) = v;
    }
    std::string want;
    for (const auto& [r, c] : shapes) {
      if (m.rows() == r && m.cols() == c) return m;
      want += (want.empty() ? "" : " or ") + std::to_string(r) + "x" + std::to_string(c);
    }
    Fail(where + "expected a " + want + " matrix (" + meaning + "), found " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
  }

  int Dimension(const std::string& key, const std::string& camera) const {
    const YAML::Node n = Find(key);
    if (!Present(n)) {
      Fail("camera \"" + camera + "\": missing image size: add \"W_" + camera + "\" and \"H_" + camera +
           "\" (integers, pixels) to " + files_);
    }
    double v = 0;
    if (!ReadNumber(n, &v) || v != std::floor(v) || v <= 0 || v > 1e6) Fail("key \"" + key + "\": expected a positive integer image size in pixels");
    return static_cast<int>(v);
  }

 private:
  std::string path_, partner_path_, files_;
  YAML::Node primary_, partner_;
};

std::vector<std::string> ReadNames(const OpenCvSource& src) {
  const YAML::Node names = src.Find("names");
  if (!OpenCvSource::Present(names)) src.Missing("names", "the sequence of camera names");
  // OpenCV's XML writes a one-element sequence as <names>"0"</names>, which reads back as
  // a scalar: one name.
  if (!names.IsSequence() && !names.IsScalar()) src.Fail("key \"names\": expected a sequence of camera names");
  std::vector<YAML::Node> items;
  if (names.IsScalar()) items.push_back(names);
  else
    for (size_t i = 0; i < names.size(); ++i) items.push_back(names[i]);
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < items.size(); ++i) {
    // Unquoted numeric names ("- 0") are kept as their text.
    if (!items[i].IsScalar()) src.Fail("key \"names\"[" + std::to_string(i) + "]: expected a camera name (a string)");
    const std::string name = items[i].Scalar();
    if (!seen.insert(name).second) src.Fail("key \"names\": camera \"" + name + "\" is listed twice");
    out.push_back(name);
  }
  if (out.empty()) src.Fail("key \"names\": the sequence is empty (no cameras)");
  return out;
}

Camera ParseCameraOpenCv(const OpenCvSource& src, const std::string& name) {
  const Eigen::Matrix3d K = src.Matrix("K_" + name, {{3, 3}}, "3x3 intrinsics in pixels");
  std::vector<double> dist;
  if (OpenCvSource::Present(src.Find("dist_" + name))) {
    const Eigen::MatrixXd d = src.Matrix("dist_" + name, {{1, 4}, {1, 5}, {1, 8}, {4, 1}, {5, 1}, {8, 1}}, "OpenCV distortion");
    dist.assign(d.data(), d.data() + d.size());
    if (std::all_of(dist.begin(), dist.end(), [](double v) { return v == 0.0; })) dist.clear();
  }
  Eigen::Matrix3d R;
  const bool has_rot = OpenCvSource::Present(src.Find("Rot_" + name)), has_r = OpenCvSource::Present(src.Find("R_" + name));
  if (!has_rot && !has_r) src.Missing("Rot_" + name + "\" or \"R_" + name, "rotation world to camera, 3x3 or 3x1 Rodrigues");
  if (has_rot) R = src.Matrix("Rot_" + name, {{3, 3}}, "3x3 rotation, world to camera");
  if (has_r) {
    const Eigen::MatrixXd r = src.Matrix("R_" + name, {{3, 1}, {1, 3}}, "Rodrigues rotation vector, world to camera");
    const Eigen::Matrix3d from_vec = AxisAngleToMatrix({r(0), r(1), r(2)});
    // EasyMocap writes both; a mismatch means one of them was edited by hand.
    if (has_rot && (from_vec - R).norm() > 1e-3) {
      src.Fail("camera \"" + name + "\": \"R_" + name + "\" (Rodrigues) and \"Rot_" + name + "\" disagree");
    }
    if (!has_rot) R = from_vec;
  }
  const Eigen::MatrixXd t = src.Matrix("T_" + name, {{3, 1}, {1, 3}}, "translation world to camera, metres");
  Matrix34d rt;
  rt << R, Eigen::Vector3d(t(0), t(1), t(2));
  const int w = src.Dimension("W_" + name, name), h = src.Dimension("H_" + name, name);
  return MakeCamera(src.path(), name, K, rt, w, h, std::move(dist));
}

bool UsableKeyName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

cv::Mat ToMat(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols; ++j) out.at<double>(i, j) = m(i, j);
  return out;
}

}  // namespace

CalibrationFormat CalibrationFormatOf(const std::string& path) {
  const std::string name = detail::Lowercase(fs::path(path).filename().string());
  const std::string ext = detail::Lowercase(fs::path(path).extension().string());
  if (name.size() > 8 && name.substr(name.size() - 8) == ".qca.txt") return CalibrationFormat::kQualisys;
  if (ext == ".json") return CalibrationFormat::k4DA;
  if (ext == ".yml" || ext == ".yaml" || ext == ".xml") return CalibrationFormat::kOpenCv;
  if (ext == ".toml") return CalibrationFormat::kToml;
  throw IoError(path + ": unknown calibration extension \"" + ext +
                "\" (expected .json for 4D-association, .yml/.yaml/.xml for OpenCV/EasyMocap, .toml for "
                "Pose2Sim/Anipose, .qca.txt for Qualisys)");
}

std::string CalibrationFormatName(CalibrationFormat format) {
  switch (format) {
    case CalibrationFormat::k4DA: return "4D-association JSON";
    case CalibrationFormat::kOpenCv: return "EasyMocap OpenCV FileStorage";
    case CalibrationFormat::kToml: return "Pose2Sim/Anipose TOML";
    case CalibrationFormat::kQualisys: return "Qualisys .qca.txt";
  }
  return "unknown";
}

std::vector<Camera> LoadCalibration(const std::string& path) {
  switch (CalibrationFormatOf(path)) {
    case CalibrationFormat::k4DA: return LoadCalibration4DA(path);
    case CalibrationFormat::kOpenCv: return LoadCalibrationOpenCv(path);
    case CalibrationFormat::kToml: return LoadCalibrationToml(path);
    case CalibrationFormat::kQualisys: return LoadCalibrationQualisys(path);
  }
  throw IoError(path + ": unknown calibration format");
}

void SaveCalibration(const std::string& path, const std::vector<Camera>& cameras) {
  switch (CalibrationFormatOf(path)) {
    case CalibrationFormat::k4DA: return SaveCalibration4DA(path, cameras);
    case CalibrationFormat::kOpenCv: return SaveCalibrationOpenCv(path, cameras);
    case CalibrationFormat::kToml: return SaveCalibrationToml(path, cameras);
    case CalibrationFormat::kQualisys: break;
  }
  throw IoError(path + ": tcap reads Qualisys .qca.txt files but does not write them (write .toml, .yml or .json)");
}

std::vector<Camera> LoadCalibration4DA(const std::string& path) {
  const nlohmann::json doc = detail::LoadJsonFile(path, detail::kMaxCalibrationFileBytes);
  if (!doc.is_object()) throw IoError(path + ": expected a JSON object keyed by camera name, found " + detail::JsonPreview(doc));
  if (doc.empty()) throw IoError(path + ": no cameras (the JSON object is empty)");
  std::vector<Camera> cameras;
  for (const auto& [name, cam] : doc.items()) cameras.push_back(ParseCamera4DA(path, name, cam));
  CheckCalibrationRanges(cameras, path);
  detail::SortByName(&cameras);
  return cameras;
}

std::vector<Camera> LoadCalibrationOpenCv(const std::string& path) {
  std::vector<Camera> cameras;
  try {
    const OpenCvSource src(path);
    for (const std::string& name : ReadNames(src)) cameras.push_back(ParseCameraOpenCv(src, name));
  } catch (const YAML::Exception& e) {
    // A node of an unexpected kind deeper than the checks above look (an alias to nothing, ...).
    throw IoError(path + ": cannot read as OpenCV FileStorage (EasyMocap's layout): " + e.what());
  }
  CheckCalibrationRanges(cameras, path);
  detail::SortByName(&cameras);
  return cameras;
}

void SaveCalibrationOpenCv(const std::string& path, const std::vector<Camera>& cameras) {
  for (const Camera& c : cameras) {
    if (!UsableKeyName(c.name())) {
      throw IoError(path + ": camera name \"" + c.name() + "\" cannot be used in OpenCV keys (use letters, digits, '_', '-')");
    }
  }
  detail::CreateParentFolder(path);
  cv::FileStorage out;
  try {
    if (!out.open(path, cv::FileStorage::WRITE)) throw IoError(path + ": cannot open the file for writing");
    out << "names" << "[";
    for (const Camera& c : cameras) out << c.name();
    out << "]";
    for (const Camera& c : cameras) {
      const std::string& n = c.name();
      out << "K_" + n << ToMat(c.K());
      // EasyMocap's readers expect a distortion entry, so "none" is written as zeros.
      std::vector<double> dist = c.distortion();
      if (dist.empty()) dist.assign(5, 0.0);
      out << "dist_" + n << cv::Mat(dist, true).reshape(1, 1);
      out << "W_" + n << c.width() << "H_" + n << c.height();
      out << "R_" + n << ToMat(MatrixToAxisAngle(c.R()));
      out << "Rot_" + n << ToMat(c.R());
      out << "T_" + n << ToMat(c.t());
    }
    out.release();
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot write the OpenCV FileStorage: " + e.what());
  }
}

void SaveCalibration4DA(const std::string& path, const std::vector<Camera>& cameras) {
  nlohmann::json doc = nlohmann::json::object();
  for (const Camera& c : cameras) {
    if (doc.contains(c.name())) throw IoError(path + ": two cameras are named \"" + c.name() + "\" (JSON keys must differ)");
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> k_rows = c.K();
    const Eigen::Matrix<double, 3, 4, Eigen::RowMajor> rt_rows = c.cam_from_world();
    nlohmann::json& cam = doc[c.name()];
    cam["K"] = std::vector<double>(k_rows.data(), k_rows.data() + 9);
    cam["RT"] = std::vector<double>(rt_rows.data(), rt_rows.data() + 12);
    cam["imgSize"] = {c.width(), c.height()};
    if (!c.distortion().empty()) cam["distCoeff"] = c.distortion();
  }
  detail::CreateParentFolder(path);
  std::ofstream out(path, std::ios::binary);
  out << doc.dump(2) << "\n";
  out.close();
  if (!out) throw IoError(path + ": cannot write the file");
}

}  // namespace tcap
