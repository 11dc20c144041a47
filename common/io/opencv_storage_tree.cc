#include "common/io/opencv_storage_tree.h"

#include <opencv2/core.hpp>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "common/io/nesting_guard.h"

namespace tcap::detail {
namespace {

// yaml-cpp's tag of a non-plain (quoted) scalar.
constexpr const char* kNonPlainTag = "!";

// Recursion is bounded: the pugixml check refused XML nested deeper than kMaxMarkupDepth.
YAML::Node ToYaml(const cv::FileNode& n) {
  if (n.isMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const cv::FileNode& child : n) out[child.name()] = ToYaml(child);
    return out;
  }
  if (n.isSeq()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const cv::FileNode& child : n) out.push_back(ToYaml(child));
    return out;
  }
  if (n.isInt()) return YAML::Node(static_cast<int>(n));
  if (n.isReal()) return YAML::Node(static_cast<double>(n));
  if (n.isString()) {
    YAML::Node out(static_cast<std::string>(n));
    out.SetTag(kNonPlainTag);
    return out;
  }
  return YAML::Node(YAML::NodeType::Null);
}

YAML::Node LoadXml(const std::string& text, const std::string& path) {
  RequireSafeMarkup(text, true, path);
  try {
    cv::FileStorage storage(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) throw IoError(path + ": cannot parse as OpenCV FileStorage XML");
    return ToYaml(storage.root());
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot parse as OpenCV FileStorage: " + e.what());
  } catch (const std::length_error& e) {
    // A corrupt string node: OpenCV sizes the std::string from the damaged bytes.
    throw IoError(path + ": cannot read as OpenCV FileStorage (a corrupt string): " + e.what());
  }
}

}  // namespace

bool IsQuotedScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == kNonPlainTag; }

YAML::Node LoadOpenCvStorageTree(const std::string& path) {
  RequireRegularFile(path, kMaxCalibrationFileBytes, "calibration file");
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw IoError(path + ": cannot read the file");
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool xml = first != std::string::npos && text[first] == '<';
  const YAML::Node root = xml ? LoadXml(text, path) : LoadSafeYaml(text, path);
  if (!root.IsMap())
    throw IoError(path + ": cannot read as OpenCV FileStorage: the top level is not a map of keys (EasyMocap's layout: "
                  "\"names\", \"K_<name>\", ...)");
  return root;
}

}  // namespace tcap::detail
