#include "common/io/nesting_guard.h"

#include <cctype>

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

void ScanXml(std::string_view text, const std::string& path) {
  int depth = 0, line = 1;
  bool in_start_tag = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (c == '\n') ++line;
    if (in_start_tag && c == '/' && next == '>') --depth;  // an empty element (<a/>) closes at once
    if (c == '>') in_start_tag = false;
    if (c != '<') continue;
    if (next == '/') {
      if (depth > 0) --depth;
    } else if (std::isalpha(static_cast<unsigned char>(next)) || next == '_' || next == ':') {
      in_start_tag = true;
      if (++depth > kMaxMarkupDepth) TooDeep(path, line, "XML elements nested deeper than " + std::to_string(kMaxMarkupDepth));
    }
  }
}

}  // namespace

void RequireShallowNesting(std::string_view text, bool xml, const std::string& path) {
  // OpenCV's readers walk C strings: a NUL inside the text derails them (a fuzzed XML file
  // crashed FileStorage::open), and no YAML or XML calibration holds one.
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw IoError(path + ": byte " + std::to_string(nul) + " is a NUL character: not a " + (xml ? "XML" : "YAML") +
                  " text file (is it the right file?)");
  if (xml) ScanXml(text, path);
  else ScanYaml(text, path);
}

}  // namespace tcap::detail
