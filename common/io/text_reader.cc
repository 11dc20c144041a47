#include "common/io/text_reader.h"

#include <charconv>
#include <fstream>
#include <sstream>

#include "common/io/io_error.h"
#include "common/io/io_util.h"

namespace tcap::detail {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Quotes a token for an error message, shortened so a binary file does not flood the terminal.
std::string Quote(std::string_view token) {
  constexpr size_t kMax = 24;
  std::string s(token.substr(0, kMax));
  if (token.size() > kMax) s += "...";
  return "'" + s + "'";
}

}  // namespace

TokenReader::TokenReader(std::string path) : path_(std::move(path)) {
  RequireRegularFile(path_, kMaxTextFileBytes, "text file");
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw IoError(path_ + ": cannot open the file for reading (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(path_ + ": read error");
  buffer_ = std::move(ss).str();
}

bool TokenReader::NextToken(std::string_view* token) {
  const size_t n = buffer_.size();
  while (pos_ < n && IsSpace(buffer_[pos_])) {
    if (buffer_[pos_] == '\n') ++line_;
    ++pos_;
  }
  token_line_ = line_;
  if (pos_ >= n) {
    *token = {};
    return false;
  }
  const size_t begin = pos_;
  while (pos_ < n && !IsSpace(buffer_[pos_])) ++pos_;
  *token = std::string_view(buffer_).substr(begin, pos_ - begin);
  return true;
}

bool TokenReader::ParseInt(std::string_view token, long long* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars rejects '+'
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size() && !token.empty();
}

bool TokenReader::ParseDouble(std::string_view token, double* value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size() && !token.empty();
}

void TokenReader::Fail(const std::string& what) const {
  throw IoError(path_ + ":" + std::to_string(token_line_) + ": " + what);
}

void TokenReader::FailExpected(const std::string& expected, std::string_view token, bool eof) const {
  if (eof) Fail(expected + ", found end of file (the file is truncated)");
  double d = 0;
  if (ParseDouble(token, &d) && !std::isfinite(d)) Fail(expected + ", found the non-finite value " + Quote(token));
  std::string_view rest = token;
  if (!rest.empty() && (rest.front() == '-' || rest.front() == '+')) rest.remove_prefix(1);
  if (!rest.empty() && std::isdigit(static_cast<unsigned char>(rest.front())) && !ParseDouble(token, &d)) {
    // "1e999" style overflow also lands here: from_chars reports it as out of range.
    Fail(expected + ", found " + Quote(token) + " (not a number, or out of range)");
  }
  Fail(expected + ", found " + Quote(token));
}

void TokenReader::ExpectEnd(const std::string& what_was_read) {
  std::string_view token;
  if (NextToken(&token)) {
    Fail("unexpected " + Quote(token) + " after " + what_was_read +
         " (trailing data: the header's counts do not match the file's contents)");
  }
}

}  // namespace tcap::detail
