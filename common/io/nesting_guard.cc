#include "common/io/nesting_guard.h"

#include <algorithm>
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

/// XML markup as OpenCV's FileStorage reader needs it to be safe: every tag, declaration,
/// comment and CDATA section closed, names where names belong, attribute values quoted,
/// elements nested at most kMaxMarkupDepth deep. OpenCV's own parser crashed on malformed
/// markup found by fuzzing (a 16-byte "<?xml versionp= ": SEGV).
class XmlScanner {
 public:
  XmlScanner(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  void Run() {
    while (i_ < text_.size()) {
      if (text_[i_] != '<') {
        ++i_;
      } else if (Starts("<!--")) {
        SkipPast("-->", "a comment");
      } else if (Starts("<![CDATA[")) {
        SkipPast("]]>", "a CDATA section");
      } else if (Starts("<!")) {
        SkipPast(">", "a <! declaration");
      } else if (Starts("<?")) {
        i_ += 2;
        Name("a <? declaration");
        Attributes("a <? declaration");
        Expect("?>", "a <? declaration");
      } else if (Starts("</")) {
        i_ += 2;
        Name("an end tag");
        Spaces();
        Expect(">", "an end tag");
        if (depth_ > 0) --depth_;
      } else {
        StartTag();
      }
    }
  }

 private:
  void StartTag() {
    ++i_;
    Name("a start tag");
    Attributes("a start tag");
    if (Starts("/>")) {
      i_ += 2;
      return;
    }
    Expect(">", "a start tag");
    if (++depth_ > kMaxMarkupDepth) TooDeep(path_, Line(), "XML elements nested deeper than " + std::to_string(kMaxMarkupDepth));
  }
  /// Attributes up to the tag's end ('>', "/>" or "?>"), each name="value" or name='value'.
  void Attributes(const char* where) {
    for (;;) {
      Spaces();
      if (i_ >= text_.size()) Fail(std::string(where) + " is not closed");
      if (text_[i_] == '>' || Starts("/>") || Starts("?>")) return;
      Name(where);
      Spaces();
      Expect("=", "an attribute");
      Spaces();
      const char quote = i_ < text_.size() ? text_[i_] : '\0';
      if (quote != '"' && quote != '\'') Fail("an attribute value in " + std::string(where) + " is not quoted");
      const size_t end = text_.find(quote, i_ + 1);
      if (end == std::string_view::npos || text_.substr(i_, end - i_).find('<') != std::string_view::npos)
        Fail("an attribute value in " + std::string(where) + " is not closed");
      i_ = end + 1;
    }
  }
  void Name(const char* where) {
    auto start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; };
    if (i_ >= text_.size() || !start(text_[i_])) Fail(std::string(where) + " has no name where one belongs");
    while (i_ < text_.size() && (start(text_[i_]) || std::isdigit(static_cast<unsigned char>(text_[i_])) ||
                                 text_[i_] == '-' || text_[i_] == '.'))
      ++i_;
  }
  void Spaces() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
  }
  bool Starts(std::string_view s) const { return text_.substr(i_, s.size()) == s; }
  void Expect(std::string_view s, const char* where) {
    if (!Starts(s)) Fail(std::string(where) + " lacks its '" + std::string(s) + "'");
    i_ += s.size();
  }
  void SkipPast(std::string_view end, const char* what) {
    const size_t at = text_.find(end, i_ + 2);
    if (at == std::string_view::npos) Fail(std::string(what) + " is not closed");
    i_ = at + end.size();
  }
  int Line() const { return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(i_), '\n')); }
  [[noreturn]] void Fail(const std::string& what) const {
    throw IoError(path_ + ":" + std::to_string(Line()) + ": not well-formed XML: " + what + " (is it the right file?)");
  }

  std::string_view text_;
  const std::string& path_;
  size_t i_ = 0;
  int depth_ = 0;
};

}  // namespace

void RequireShallowNesting(std::string_view text, bool xml, const std::string& path) {
  // OpenCV's readers walk C strings: a NUL inside the text derails them (a fuzzed XML file
  // crashed FileStorage::open), and no YAML or XML calibration holds one.
  if (const size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw IoError(path + ": byte " + std::to_string(nul) + " is a NUL character: not a " + (xml ? "XML" : "YAML") +
                  " text file (is it the right file?)");
  if (xml) XmlScanner(text, path).Run();
  else ScanYaml(text, path);
}

}  // namespace tcap::detail
