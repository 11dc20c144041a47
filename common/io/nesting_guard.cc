#include "common/io/nesting_guard.h"

#include <algorithm>
#include <cctype>

#include <pugixml.hpp>
#include <yaml-cpp/yaml.h>

#include "common/io/io_error.h"

namespace tcap::detail {
namespace {

[[noreturn]] void TooDeep(const std::string& path, int line, const std::string& what) {
  throw IoError(path + ":" + std::to_string(line) + ": " + what + " (tcap's calibration files nest 3 deep; is it the right file?)");
}

// Block-sequence dashes that open a line ("- - - x"): each one is a nesting level.
int LeadingDashes(std::string_view text, size_t* i) {
  int dashes = 0;
  while (*i < text.size() && text[*i] == '-' && (*i + 1 == text.size() || text[*i + 1] == ' ' || text[*i + 1] == '\n')) {
    ++dashes;
    ++*i;
    while (*i < text.size() && text[*i] == ' ') ++*i;
  }
  return dashes;
}

void ScanYaml(std::string_view text, const std::string& path) {
  int depth = 0, line = 1;
  char quote = 0;
  bool line_start = true;
  for (size_t i = 0; i < text.size(); ++i) {
    if (line_start) {
      line_start = false;
      size_t indent = 0;
      while (i < text.size() && text[i] == ' ') ++i, ++indent;
      if (indent > static_cast<size_t>(kMaxYamlIndent)) TooDeep(path, line, "indented more than " + std::to_string(kMaxYamlIndent) + " columns");
      if (LeadingDashes(text, &i) > kMaxMarkupDepth) {
        TooDeep(path, line, "more than " + std::to_string(kMaxMarkupDepth) + " nested sequences on one line");
      }
      if (i >= text.size()) break;
    }
    const char c = text[i];
    // Quotes and comments open only at a token's start ("it's" is no quote, "a#b" no
    // comment), and a quote ends with its line: wherever the scan and the parser could
    // disagree, the scan counts more levels, never fewer.
    const bool token_start = i == 0 || std::string_view(" \t:[{,-").find(text[i - 1]) != std::string_view::npos;
    if (c == '\n') {
      ++line;
      line_start = true;
      quote = 0;
    } else if (quote != 0) {
      if (c == quote) quote = 0;
      else if (c == '\\' && quote == '"' && i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if ((c == '"' || c == '\'') && token_start) {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxMarkupDepth) TooDeep(path, line, "nested deeper than " + std::to_string(kMaxMarkupDepth) + " [ ] / { } levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

int LineOf(std::string_view text, std::ptrdiff_t offset) {
  offset = std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

/// The deepest element of a parsed XML document (pugixml walks it without recursion).
class DeepestElement : public pugi::xml_tree_walker {
 public:
  bool for_each(pugi::xml_node& node) override {
    if (node.type() == pugi::node_element && depth() + 1 > depth_) depth_ = depth() + 1, node_ = node;
    return depth_ <= kMaxMarkupDepth;
  }
  int depth_ = 0;
  pugi::xml_node node_;
};

/// OpenCV's XML parser crashed on malformed markup found by fuzzing (a 16-byte
/// "<?xml versionp= ": SEGV), so the text must first parse as XML (pugixml: tags,
/// declarations, comments, attributes), and nest at most kMaxMarkupDepth elements deep.
void CheckXml(std::string_view text, const std::string& path) {
  pugi::xml_document doc;
  const unsigned options = pugi::parse_default | pugi::parse_declaration | pugi::parse_pi | pugi::parse_doctype;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size(), options);
  if (!parsed)
    throw IoError(path + ":" + std::to_string(LineOf(text, parsed.offset)) + ": not well-formed XML: " + parsed.description() +
                  " (is it the right file?)");
  DeepestElement deepest;
  doc.traverse(deepest);
  if (deepest.depth_ > kMaxMarkupDepth)
    TooDeep(path, LineOf(text, deepest.node_.offset_debug()), "XML elements nested deeper than " + std::to_string(kMaxMarkupDepth));
}

/// No YAML or XML calibration holds a NUL, and OpenCV's XML reader walks C strings, where
/// one derailed it (a fuzzed file crashed FileStorage::open).
void RequireNoNul(std::string_view text, bool xml, const std::string& path) {
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw IoError(path + ": byte " + std::to_string(nul) + " is a NUL character: not a " + (xml ? "XML" : "YAML") +
                  " text file (is it the right file?)");
}

}  // namespace

YAML::Node LoadSafeYaml(std::string_view text, const std::string& path) {
  RequireNoNul(text, false, path);
  ScanYaml(text, path);  // before yaml-cpp, which recurses per level
  try {
    return YAML::Load(std::string(text));  // not LoadAll: yaml-cpp 0.7 loops forever on " ," there
  } catch (const YAML::Exception& e) {
    throw IoError(path + ":" + std::to_string(e.mark.line + 1) + ": not well-formed YAML: " + e.msg + " (is it the right file?)");
  }
}

void RequireSafeMarkup(std::string_view text, bool xml, const std::string& path) {
  if (xml) {
    RequireNoNul(text, true, path);
    CheckXml(text, path);
  } else {
    LoadSafeYaml(text, path);
  }
}

}  // namespace tcap::detail
