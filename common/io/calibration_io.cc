#include "common/io/calibration_io.h"

#include <opencv2/core.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include "common/geometry/rotation.h"
#include "common/io/calibration_qualisys.h"
#include "common/io/camera_ranges.h"
#include "common/io/calibration_toml.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "common/io/json_util.h"
#include "common/io/nesting_guard.h"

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

// The key lookup over one or two FileStorage files, with error messages naming both.
class OpenCvSource {
 public:
  explicit OpenCvSource(const std::string& path) : path_(path) {
    Open(path, &primary_);
    const fs::path partner = PartnerFile(path);
    if (!partner.empty() && fs::exists(partner)) {
      partner_path_ = partner.string();
      Open(partner_path_, &partner_);
    }
    files_ = partner_path_.empty() ? path_ : path_ + " and " + partner_path_;
  }

  const std::string& path() const { return path_; }

  cv::FileNode Find(const std::string& key) const {
    cv::FileNode n = primary_[key];
    if (n.isNone() && partner_.isOpened()) n = partner_[key];
    return n;
  }

  [[noreturn]] void Fail(const std::string& what) const { throw IoError(path_ + ": " + what); }
  [[noreturn]] void Missing(const std::string& key, const std::string& meaning) const {
    Fail("missing key \"" + key + "\" (" + meaning + "; looked in " + files_ + ")");
  }

  // Reads an opencv-matrix node as doubles, checking the shape (rows x cols, or the transposed
  // vector shape when `vector_ok`) and finiteness.
  cv::Mat Matrix(const std::string& key, const std::vector<std::pair<int, int>>& shapes, const std::string& meaning) const {
    const cv::FileNode n = Find(key);
    if (n.isNone()) Missing(key, meaning);
    cv::Mat m;
    if (n.isMap()) {
      // OpenCV allocates rows x cols before reading the data: bound them first (a corrupt
      // "rows" made it ask for 16 GiB).
      const cv::FileNode rows = n["rows"], cols = n["cols"];
      const auto small = [](const cv::FileNode& v) { return v.isInt() && static_cast<int>(v) >= 1 && static_cast<int>(v) <= 16; };
      if (!small(rows) || !small(cols)) Fail("key \"" + key + "\": \"rows\" and \"cols\" must be integers in 1..16 (" + meaning + ")");
      try {
        n >> m;
      } catch (const cv::Exception& e) {
        Fail("key \"" + key + "\": cannot read an opencv-matrix: " + e.what());
      }
    }
    if (m.empty()) Fail("key \"" + key + "\": expected an opencv-matrix (" + meaning + ")");
    bool ok = false;
    std::string want;
    for (const auto& [r, c] : shapes) {
      ok = ok || (m.rows == r && m.cols == c);
      want += (want.empty() ? "" : " or ") + std::to_string(r) + "x" + std::to_string(c);
    }
    if (!ok || m.channels() != 1) {
      Fail("key \"" + key + "\": expected a " + want + " matrix (" + meaning + "), found " + std::to_string(m.rows) + "x" +
           std::to_string(m.cols) + (m.channels() != 1 ? " with " + std::to_string(m.channels()) + " channels" : ""));
    }
    m.convertTo(m, CV_64F);
    for (int i = 0; i < m.rows; ++i)
      for (int j = 0; j < m.cols; ++j)
        if (!std::isfinite(m.at<double>(i, j))) {
          Fail("key \"" + key + "\": entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
        }
    return m;
  }

  int Dimension(const std::string& key, const std::string& camera) const {
    const cv::FileNode n = Find(key);
    if (n.isNone()) {
      Fail("camera \"" + camera + "\": missing image size: add \"W_" + camera + "\" and \"H_" + camera +
           "\" (integers, pixels) to " + files_);
    }
    double v = 0;
    if (n.isInt() || n.isReal()) v = static_cast<double>(n);
    if (!(n.isInt() || n.isReal()) || v != std::floor(v) || v <= 0 || v > 1e6) {
      Fail("key \"" + key + "\": expected a positive integer image size in pixels");
    }
    return static_cast<int>(v);
  }

 private:
  static void Open(const std::string& file, cv::FileStorage* fs) {
    detail::RequireRegularFile(file, detail::kMaxCalibrationFileBytes, "calibration file");
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t first = text.find_first_not_of(" \t\r\n");
    detail::RequireSafeMarkup(text, first != std::string::npos && text[first] == '<', file);
    try {
      if (!fs->open(file, cv::FileStorage::READ)) throw IoError(file + ": cannot open the file for reading (does it exist?)");
    } catch (const cv::Exception& e) {
      throw IoError(file + ": cannot parse as OpenCV FileStorage: " + e.what());
    }
  }

  std::string path_, partner_path_, files_;
  cv::FileStorage primary_, partner_;
};

std::vector<std::string> ReadNames(const OpenCvSource& src) {
  const cv::FileNode names = src.Find("names");
  if (names.isNone()) src.Missing("names", "the sequence of camera names");
  if (!names.isSeq()) src.Fail("key \"names\": expected a sequence of camera names");
  std::vector<std::string> out;
  std::set<std::string> seen;
  int i = 0;
  for (const cv::FileNode& n : names) {
    std::string name;
    // Unquoted numeric names ("- 0") come back as ints; keep them as their text.
    if (n.isString()) name = static_cast<std::string>(n);
    else if (n.isInt()) name = std::to_string(static_cast<int>(n));
    else src.Fail("key \"names\"[" + std::to_string(i) + "]: expected a camera name (a string)");
    if (!seen.insert(name).second) src.Fail("key \"names\": camera \"" + name + "\" is listed twice");
    out.push_back(name);
    ++i;
  }
  if (out.empty()) src.Fail("key \"names\": the sequence is empty (no cameras)");
  return out;
}

Camera ParseCameraOpenCv(const OpenCvSource& src, const std::string& name) {
  const cv::Mat k = src.Matrix("K_" + name, {{3, 3}}, "3x3 intrinsics in pixels");
  Eigen::Matrix3d K;
  for (int i = 0; i < 9; ++i) K(i / 3, i % 3) = k.at<double>(i / 3, i % 3);
  std::vector<double> dist;
  if (!src.Find("dist_" + name).isNone()) {
    const cv::Mat d = src.Matrix("dist_" + name, {{1, 4}, {1, 5}, {1, 8}, {4, 1}, {5, 1}, {8, 1}}, "OpenCV distortion");
    dist.assign(d.begin<double>(), d.end<double>());
    if (std::all_of(dist.begin(), dist.end(), [](double v) { return v == 0.0; })) dist.clear();
  }
  Eigen::Matrix3d R;
  const bool has_rot = !src.Find("Rot_" + name).isNone(), has_r = !src.Find("R_" + name).isNone();
  if (!has_rot && !has_r) src.Missing("Rot_" + name + "\" or \"R_" + name, "rotation world to camera, 3x3 or 3x1 Rodrigues");
  if (has_rot) {
    const cv::Mat r = src.Matrix("Rot_" + name, {{3, 3}}, "3x3 rotation, world to camera");
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = r.at<double>(i / 3, i % 3);
  }
  if (has_r) {
    const cv::Mat r = src.Matrix("R_" + name, {{3, 1}, {1, 3}}, "Rodrigues rotation vector, world to camera");
    const Eigen::Matrix3d from_vec = AxisAngleToMatrix({r.at<double>(0), r.at<double>(1), r.at<double>(2)});
    // EasyMocap writes both; a mismatch means one of them was edited by hand.
    if (has_rot && (from_vec - R).norm() > 1e-3) {
      src.Fail("camera \"" + name + "\": \"R_" + name + "\" (Rodrigues) and \"Rot_" + name + "\" disagree");
    }
    if (!has_rot) R = from_vec;
  }
  const cv::Mat t = src.Matrix("T_" + name, {{3, 1}, {1, 3}}, "translation world to camera, metres");
  Matrix34d rt;
  rt << R, Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2));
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
  } catch (const cv::Exception& e) {
    // OpenCV asserts on shapes it cannot read (a top level that is no map, ...).
    throw IoError(path + ": cannot read as OpenCV FileStorage (expected a map of keys, EasyMocap's layout): " + e.what());
  } catch (const std::length_error& e) {
    // A corrupt string node: OpenCV sizes the std::string from the damaged bytes.
    throw IoError(path + ": cannot read as OpenCV FileStorage (a corrupt string): " + e.what());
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
