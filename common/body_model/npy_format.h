#pragma once
/// @file The .npy array format (NumPy's format description, NEP 1): header dictionary and
/// dtype parsing, and the conversion of raw little-endian items to doubles. Internal to
/// npz_reader.cc.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/body_model/npz_reader.h"

namespace tcap::npy {

/// A parsed .npy dtype: kind 'f', 'i', 'u' or 'b' and the item size in bytes.
struct DType {
  char kind = 0;  // 'f', 'i', 'u' or 'b'
  int size = 0;   // bytes
};

/// Throws IoError "<path>: entry '<entry>': <what>".
[[noreturn]] void FailEntry(const std::string& path, const std::string& entry, const std::string& what);

/// The dtype of a supported descr, or false with an explanation of why it is not supported.
bool ParseDType(const std::string& descr, DType* type, std::string* why);

/// Parses the Python-literal header dict of a .npy entry (its 'descr', 'fortran_order' and
/// 'shape'). @throws IoError naming `path` and `entry` when it is malformed.
NpyHeader ParseHeaderDict(const std::string& s, const std::string& path, const std::string& entry);

/// Converts `count` little-endian items of `type` at `src` to doubles at `dst`.
void Convert(const unsigned char* src, size_t count, DType type, double* dst);

/// Reorders column-major (Fortran) `values` of `shape` into C order.
std::vector<double> FortranToC(const std::vector<double>& values, const std::vector<int64_t>& shape);

}  // namespace tcap::npy
