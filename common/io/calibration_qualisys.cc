#include "common/io/calibration_qualisys.h"

#include <pugixml.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/io/camera_ranges.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"

namespace tcap {
namespace {

// Qualisys stores pixel quantities in sub-pixels of 1/64 px.
constexpr double kSubPixelsPerPixel = 64.0;

// One <camera> element with the words that name it in error messages.
class CameraElement {
 public:
  CameraElement(const std::string& path, const pugi::xml_node& node, std::string label)
      : path_(path), node_(node), label_(std::move(label)) {}

  [[noreturn]] void Fail(const std::string& what) const { throw IoError(path_ + ": " + label_ + ": " + what); }

  pugi::xml_node Child(const char* name) const {
    const pugi::xml_node child = node_.child(name);
    if (!child) Fail(std::string("missing element <") + name + ">");
    return child;
  }

  // A finite number from `attribute` of `element`; `fallback` (when given) replaces a missing one.
  double Number(const pugi::xml_node& element, const char* attribute, const double* fallback = nullptr) const {
    const pugi::xml_attribute a = element.attribute(attribute);
    const std::string where = std::string("<") + element.name() + "> attribute \"" + attribute + "\"";
    if (!a) {
      if (fallback) return *fallback;
      Fail("missing " + where);
    }
    const std::string text = a.value();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
      Fail(where + ": expected a finite number, found \"" + text + "\"");
    }
    return v;
  }

  double OptionalNumber(const pugi::xml_node& element, const char* attribute, double fallback) const {
    return Number(element, attribute, &fallback);
  }

  const pugi::xml_node& node() const { return node_; }

 private:
  const std::string& path_;
  pugi::xml_node node_;
  std::string label_;
};

bool IsVideoCamera(const pugi::xml_node& camera) {
  const pugi::xml_attribute model = camera.attribute("model");
  if (!model) return true;
  const std::string m = detail::Lowercase(model.value());
  return m == "none" || m.find("video") != std::string::npos;
}

// K in pixels from <intrinsic> (sub-pixels, sensor origin) and <fov_video> (the image window).
Eigen::Matrix3d Intrinsics(const CameraElement& cam, const pugi::xml_node& intrinsic, double left, double top) {
  if (cam.OptionalNumber(intrinsic, "skew", 0.0) != 0.0) {
    cam.Fail("<intrinsic> attribute \"skew\" is not zero: skewed sensors are not supported");
  }
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = cam.Number(intrinsic, "focalLengthU") / kSubPixelsPerPixel;
  K(1, 1) = cam.Number(intrinsic, "focalLengthV") / kSubPixelsPerPixel;
  K(0, 2) = cam.Number(intrinsic, "centerPointU") / kSubPixelsPerPixel - left;
  K(1, 2) = cam.Number(intrinsic, "centerPointV") / kSubPixelsPerPixel - top;
  return K;
}

// OpenCV (k1, k2, p1, p2[, k3]); none when all are zero, as the other readers return it.
std::vector<double> Distortion(const CameraElement& cam, const pugi::xml_node& intrinsic) {
  std::vector<double> d = {cam.Number(intrinsic, "radialDistortion1"), cam.Number(intrinsic, "radialDistortion2"),
                           cam.Number(intrinsic, "tangentalDistortion1"), cam.Number(intrinsic, "tangentalDistortion2")};
  const double k3 = cam.OptionalNumber(intrinsic, "radialDistortion3", 0.0);
  if (k3 != 0.0) d.push_back(k3);
  if (std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; })) d.clear();
  return d;
}

// cam_from_world (metres, OpenCV axes) from <transform>.
Eigen::Matrix<double, 3, 4> CamFromWorld(const CameraElement& cam, const pugi::xml_node& transform) {
  static const char* const kEntries[9] = {"r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"};
  Eigen::Matrix3d qualisys_from_world;
  for (int i = 0; i < 9; ++i) qualisys_from_world(i / 3, i % 3) = cam.Number(transform, kEntries[i]);
  const Eigen::Vector3d centre_mm(cam.Number(transform, "x"), cam.Number(transform, "y"), cam.Number(transform, "z"));
  // Turning Qualisys's camera frame by pi about its x axis gives OpenCV's.
  const Eigen::Matrix3d R = Eigen::Vector3d(1, -1, -1).asDiagonal() * qualisys_from_world;
  Eigen::Matrix<double, 3, 4> rt;
  rt << R, -R * (centre_mm / 1000.0);
  return rt;
}

Camera ParseCamera(const CameraElement& cam, const std::string& name) {
  if (cam.OptionalNumber(cam.node(), "viewrotation", 0.0) != 0.0) {
    cam.Fail("attribute \"viewrotation\" is not 0: rotated camera views are not supported (rotate the "
             "calibration in QTM or export the camera unrotated)");
  }
  const pugi::xml_node fov = cam.Child("fov_video");
  const double left = cam.Number(fov, "left"), top = cam.Number(fov, "top");
  const double w = cam.Number(fov, "right") - left + 1, h = cam.Number(fov, "bottom") - top + 1;
  if (w != std::floor(w) || h != std::floor(h) || w <= 0 || h <= 0 || w > 1e6 || h > 1e6) {
    cam.Fail("<fov_video>: left/top/right/bottom must be whole pixels with right >= left and bottom >= top");
  }
  const pugi::xml_node intrinsic = cam.Child("intrinsic");
  const Eigen::Matrix3d K = Intrinsics(cam, intrinsic, left, top);
  std::vector<double> dist = Distortion(cam, intrinsic);
  const Eigen::Matrix<double, 3, 4> rt = CamFromWorld(cam, cam.Child("transform"));
  try {
    return Camera(name, K, rt, static_cast<int>(w), static_cast<int>(h), std::move(dist));
  } catch (const std::invalid_argument& e) {
    cam.Fail(e.what());
  }
}

pugi::xml_node CamerasElement(const std::string& path, const pugi::xml_document& doc) {
  const pugi::xml_node root = doc.child("calibration");
  if (!root) throw IoError(path + ": expected a <calibration> root element (a Qualisys .qca.txt file)");
  const pugi::xml_node cameras = root.child("cameras");
  if (!cameras || !cameras.child("camera")) throw IoError(path + ": no <camera> elements under <calibration><cameras>");
  return cameras;
}

}  // namespace

std::vector<Camera> LoadCalibrationQualisys(const std::string& path, std::vector<std::string>* skipped) {
  detail::RequireRegularFile(path, detail::kMaxCalibrationFileBytes, "calibration file");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) {
    throw IoError(path + ": not valid XML: " + parsed.description() + " at byte " + std::to_string(parsed.offset));
  }
  std::vector<Camera> cameras;
  std::set<std::string> names;
  std::string models;
  int index = 0;
  for (const pugi::xml_node& node : CamerasElement(path, doc).children("camera")) {
    ++index;
    const pugi::xml_attribute serial = node.attribute("serial");
    const std::string element = "<camera> " + std::to_string(index);
    const CameraElement cam(path, node, serial ? "camera \"" + std::string(serial.value()) + "\" (" + element + ")" : element);
    if (!serial || std::string(serial.value()).empty()) cam.Fail("missing attribute \"serial\" (the camera's name)");
    const std::string name = serial.value();
    if (!IsVideoCamera(node)) {
      const std::string model = node.attribute("model").value();
      if (skipped) skipped->push_back(name + " (model \"" + model + "\")");
      models += (models.empty() ? "" : ", ") + model;
      continue;
    }
    if (!names.insert(name).second) cam.Fail("serial \"" + name + "\" is used by two cameras");
    cameras.push_back(ParseCamera(cam, name));
  }
  if (cameras.empty()) {
    throw IoError(path + ": no video camera (kept: model absent, \"none\" or containing \"video\"; found " + models + ")");
  }
  CheckCalibrationRanges(cameras, path);
  detail::SortByName(&cameras);
  return cameras;
}

}  // namespace tcap
