#pragma once
/// @file Internal helper of common/io: safe parsing of the YAML and XML text of calibration
/// files. YAML is parsed by yaml-cpp after a pre-scan of nesting depth (yaml-cpp recurses per
/// level, and 100k nested sequences overflow a stack); XML is checked for well-formedness and
/// depth before OpenCV's FileStorage sees it (its XML parser crashed on malformed text found
/// by fuzzing). tcap's calibration files nest 3 deep.

#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace tcap::detail {

/// Deepest nesting accepted (YAML flow brackets, block sequence dashes on one line, XML
/// elements), and the widest YAML indentation in columns.
inline constexpr int kMaxMarkupDepth = 64, kMaxYamlIndent = 256;

/// Parses `text` as one YAML document (yaml-cpp; OpenCV's "%YAML:1.0" line is a directive
/// yaml-cpp ignores) once it holds no NUL, nests at most kMaxMarkupDepth deep and indents
/// at most kMaxYamlIndent columns. The depth scan is conservative: quoted text and comments
/// are skipped, anything else that opens a level counts. `path` names the file in messages.
/// @throws IoError "<path>:<line>: nested deeper than ..." or "...: not well-formed YAML: ...".
YAML::Node LoadSafeYaml(std::string_view text, const std::string& path);

/// Throws unless `text` (YAML when `xml` is false) passes LoadSafeYaml's checks, or holds no
/// NUL, parses as XML (pugixml) and nests at most kMaxMarkupDepth elements deep.
/// @throws IoError naming `path` and the line, as LoadSafeYaml does.
void RequireSafeMarkup(std::string_view text, bool xml, const std::string& path);

}  // namespace tcap::detail
