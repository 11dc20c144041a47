#pragma once
/// @file Internal helper of common/io: a fast whitespace-token reader for the text formats
/// (4D-association detections, Shelf ground truth) that reports errors as `file:line: ...`.

#include <cmath>
#include <string>
#include <string_view>

namespace tcap::detail {

/// Reads a whole text file into memory and hands out whitespace-separated tokens while
/// counting lines. The formats are `>>`-style token streams (FORMAT.md 0), so line breaks
/// carry no meaning for parsing; lines are tracked only so errors can point at them.
/// Describe callbacks are invoked only on failure, so the hot path builds no strings.
class TokenReader {
 public:
  /// Loads `path`. @throws IoError when the file cannot be opened or read, or is not a
  /// regular file of at most kMaxTextFileBytes (RequireRegularFile).
  explicit TokenReader(std::string path);

  /// The path as given, used as the prefix of every error message.
  const std::string& path() const { return path_; }
  /// Line (1-based) of the most recently read token; the last line at end of file.
  int line() const { return token_line_; }

  /// Reads an integer token. `describe()` returns "context: expected what" and is only
  /// called to build the error message. @throws IoError on end of file or a non-integer.
  template <typename Describe>
  long long ReadInt(Describe&& describe) {
    std::string_view token;
    long long value = 0;
    const bool eof = !NextToken(&token);
    if (eof || !ParseInt(token, &value)) FailExpected(describe(), token, eof);
    return value;
  }

  /// Reads a finite floating-point token (NaN, inf and overflow are rejected).
  /// @throws IoError on end of file, a non-number or a non-finite value.
  template <typename Describe>
  double ReadDouble(Describe&& describe) {
    std::string_view token;
    double value = 0;
    const bool eof = !NextToken(&token);
    if (eof || !ParseDouble(token, &value) || !std::isfinite(value)) FailExpected(describe(), token, eof);
    return value;
  }

  /// @throws IoError if any token is left, e.g. more frames than the header announced.
  void ExpectEnd(const std::string& what_was_read);

  /// Throws IoError with message "<path>:<line of last token>: <what>".
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  bool NextToken(std::string_view* token);
  static bool ParseInt(std::string_view token, long long* value);
  static bool ParseDouble(std::string_view token, double* value);
  [[noreturn]] void FailExpected(const std::string& expected, std::string_view token, bool eof) const;

  std::string path_;
  std::string buffer_;
  size_t pos_ = 0;
  int line_ = 1;        // line of the read position
  int token_line_ = 1;  // line of the last token handed out
};

}  // namespace tcap::detail
