#pragma once
/// @file Internal helper of common/io: a pre-check of YAML and XML text for nesting depth
/// and well-formedness, run before the text reaches OpenCV's FileStorage (which overflows
/// the stack on 100k nested sequences, and hung or crashed on malformed text found by
/// fuzzing; tcap's calibration files nest 3 deep).

#include <string>
#include <string_view>

namespace tcap::detail {

/// Deepest nesting RequireSafeMarkup accepts (YAML flow brackets, block sequence
/// dashes on one line, XML elements), and the widest YAML indentation in columns.
inline constexpr int kMaxMarkupDepth = 64, kMaxYamlIndent = 256;

/// Throws unless `text` (YAML when `xml` is false) holds no NUL, nests at most
/// kMaxMarkupDepth deep and indents at most kMaxYamlIndent columns (YAML), and parses as
/// YAML (yaml-cpp) or XML (pugixml): OpenCV's parsers hung or crashed on malformed text.
/// Conservative: quoted YAML text and comments are skipped, anything else that opens a
/// level counts. `path` names the file in messages.
/// @throws IoError "<path>:<line>: nested deeper than ..." or "...: not well-formed XML|YAML: ...".
void RequireSafeMarkup(std::string_view text, bool xml, const std::string& path);

}  // namespace tcap::detail
