#include "common/body_model/npy_format.h"

#include <cstdint>
#include <cstring>
#include <limits>

#include "common/io/io_error.h"

namespace tcap::npy {

void FailEntry(const std::string& path, const std::string& entry, const std::string& what) {
  throw IoError(path + ": entry '" + entry + "': " + what);
}


/// The dtype of a supported descr, or an explanation of why it is not supported.
bool ParseDType(const std::string& descr, DType* type, std::string* why) {
  if (descr.empty() || descr[0] == '[') {
    *why = "structured dtype " + descr + " is not supported";
    return false;
  }
  if (descr.find('O') != std::string::npos) {
    *why = "object array (dtype '" + descr + "': pickled Python objects) is not supported; save it as a numeric "
           "array (e.g. a scipy sparse matrix via .toarray())";
    return false;
  }
  *why = "unsupported dtype '" + descr + "' (supported: little-endian f4, f8, i1-i8, u1-u8 and b1)";
  if (descr.size() < 3) return false;
  const char order = descr[0];
  const char kind = descr[1];
  int size = 0;
  for (size_t i = 2; i < descr.size(); ++i) {
    if (descr[i] < '0' || descr[i] > '9' || size > 100) return false;
    size = 10 * size + (descr[i] - '0');
  }
  if (order != '<' && order != '|' && order != '=' && !(order == '>' && size == 1)) return false;
  const bool ok = (kind == 'f' && (size == 4 || size == 8)) ||
                  ((kind == 'i' || kind == 'u') && (size == 1 || size == 2 || size == 4 || size == 8)) ||
                  (kind == 'b' && size == 1);
  if (!ok) return false;
  *type = DType{kind, size};
  return true;
}

/// Parses the Python-literal header dict of a .npy entry, e.g.
/// "{'descr': '<f8', 'fortran_order': False, 'shape': (10475, 3), }", by looking up its three keys.
NpyHeader ParseHeaderDict(const std::string& s, const std::string& path, const std::string& entry) {
  auto fail = [&](const std::string& what) {
    FailEntry(path, entry, "malformed .npy header: " + what + " in \"" + s + "\"");
  };
  auto value = [&](const std::string& key) {  // index of the first non-space after `key`'s colon
    size_t at = s.find("'" + key + "'");
    if (at == std::string::npos) at = s.find("\"" + key + "\"");
    if (at == std::string::npos) fail("no '" + key + "' key");
    at = s.find_first_not_of(" \t", at + key.size() + 2);
    if (at == std::string::npos || s[at] != ':') fail("no ':' after '" + key + "'");
    at = s.find_first_not_of(" \t", at + 1);
    if (at == std::string::npos) fail("no value for '" + key + "'");
    return at;
  };
  if (s.empty() || s[0] != '{') fail("not a dict");
  NpyHeader h;
  size_t at = value("descr");
  if (s[at] == '[') {  // a structured dtype's list, kept as text
    const size_t close = s.rfind(']');
    h.dtype = s.substr(at, close == std::string::npos || close < at ? 1 : close - at + 1);
  } else {
    const size_t close = s[at] == '\'' || s[at] == '"' ? s.find(s[at], at + 1) : std::string::npos;
    if (close == std::string::npos) fail("'descr' is not a quoted string");
    h.dtype = s.substr(at + 1, close - at - 1);
  }
  at = value("fortran_order");
  if (s.compare(at, 4, "True") != 0 && s.compare(at, 5, "False") != 0) fail("'fortran_order' is not True/False");
  h.fortran_order = s[at] == 'T';
  at = value("shape");
  if (s[at] != '(') fail("'shape' is not a tuple");
  for (++at;;) {
    at = s.find_first_not_of(" \t", at);
    if (at == std::string::npos) fail("unterminated 'shape'");
    if (s[at] == ')') break;
    if (s[at] < '0' || s[at] > '9') fail("'shape' holds a non-integer");
    int64_t d = 0;
    for (; at < s.size() && s[at] >= '0' && s[at] <= '9'; ++at) {
      if (d > (std::numeric_limits<int64_t>::max() - 9) / 10) fail("dimension too large");
      d = 10 * d + (s[at] - '0');
    }
    if (at < s.size() && s[at] == 'L') ++at;  // Python 2 longs
    h.shape.push_back(d);
    at = s.find_first_not_of(" \t", at);
    if (at != std::string::npos && s[at] == ',') ++at;
    else if (at == std::string::npos || s[at] != ')') fail("expected ',' or ')' in 'shape'");
  }
  return h;
}

namespace {

template <typename T>
void ConvertChunk(const unsigned char* src, size_t count, double* dst) {
  for (size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    dst[i] = static_cast<double>(v);
  }
}

}  // namespace

void Convert(const unsigned char* src, size_t count, DType type, double* dst) {
  switch (type.kind) {
    case 'f':
      return type.size == 4 ? ConvertChunk<float>(src, count, dst) : ConvertChunk<double>(src, count, dst);
    case 'b':
      for (size_t i = 0; i < count; ++i) dst[i] = src[i] != 0 ? 1.0 : 0.0;
      return;
    case 'i':
      if (type.size == 1) return ConvertChunk<int8_t>(src, count, dst);
      if (type.size == 2) return ConvertChunk<int16_t>(src, count, dst);
      if (type.size == 4) return ConvertChunk<int32_t>(src, count, dst);
      return ConvertChunk<int64_t>(src, count, dst);
    default:
      if (type.size == 1) return ConvertChunk<uint8_t>(src, count, dst);
      if (type.size == 2) return ConvertChunk<uint16_t>(src, count, dst);
      if (type.size == 4) return ConvertChunk<uint32_t>(src, count, dst);
      return ConvertChunk<uint64_t>(src, count, dst);
  }
}

/// Reorders column-major (Fortran) `values` of `shape` into C order.
std::vector<double> FortranToC(const std::vector<double>& values, const std::vector<int64_t>& shape) {
  const size_t n = shape.size();
  std::vector<double> out(values.size());
  std::vector<int64_t> stride(n), index(n, 0);  // Fortran strides
  int64_t s = 1;
  for (size_t k = 0; k < n; ++k) stride[k] = s, s *= shape[k];
  int64_t f = 0;
  for (size_t c = 0; c < out.size(); ++c) {
    out[c] = values[static_cast<size_t>(f)];
    for (size_t k = n; k-- > 0;) {  // advance the C-order multi-index, last dimension fastest
      f += stride[k];
      if (++index[k] < shape[k]) break;
      f -= stride[k] * shape[k];
      index[k] = 0;
    }
  }
  return out;
}


}  // namespace tcap::npy
