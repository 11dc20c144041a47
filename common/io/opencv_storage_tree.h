#pragma once
/// @file Internal helper of common/io: an OpenCV FileStorage file (EasyMocap's intri.yml /
/// extri.yml, or .xml) read into a yaml-cpp tree, so that one reader serves both syntaxes.
/// OpenCV's own YAML parser never sees the text: it looped forever on malformed YAML found by
/// fuzzing (`tcap calibration convert` spun at 100 % CPU), more than one trigger each time.

#include <string>

#include <yaml-cpp/yaml.h>

namespace tcap::detail {

/// Reads `path` (at most kMaxCalibrationFileBytes): .yml/.yaml through yaml-cpp, .xml through
/// OpenCV's FileStorage (after the pugixml check of nesting_guard.h) converted node by node.
/// Strings (quoted YAML scalars, OpenCV string nodes) carry yaml-cpp's non-plain tag "!", so
/// a quoted "640" is no number. The top level must be a map.
/// @throws IoError naming the file (and the line where known) and what is wrong.
YAML::Node LoadOpenCvStorageTree(const std::string& path);

/// True for a scalar that was written as a string (quoted), not as a number.
bool IsQuotedScalar(const YAML::Node& node);

}  // namespace tcap::detail
