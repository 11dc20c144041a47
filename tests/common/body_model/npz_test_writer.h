#pragma once
/// @file Test-only writer of .npz archives laid out as numpy.savez / savez_compressed write
/// them (Python's zipfile with force_zip64=True): every local header holds 0xFFFFFFFF sizes
/// and the real ones in a zip64 extra field (tag 0x0001); entries are stored or raw-deflated
/// with zlib; each .npy is format 1.0 with its header padded with spaces to a multiple of 64
/// bytes and ended by '\n'. Options add what numpy writes only for huge archives (zip64
/// extras in the central directory, the zip64 end record and locator), to test those paths.

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tcap::testing_npz {

/// Appends `v` to `out` as `bytes` little-endian bytes.
inline void PutLE(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

/// numpy's text of a shape: "()", "(5,)", "(2, 3)".
inline std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

/// The magic, version, length and header dict of a .npy file of format `version` (1, 2 or
/// 3); `descr` is written quoted as given (any text, so that tests can write bad dtypes).
inline std::string NpyHeaderBytes(const std::string& descr, const std::vector<int64_t>& shape, bool fortran_order,
                                  int version = 1) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran_order ? "True" : "False") +
                     ", 'shape': " + ShapeText(shape) + ", }";
  const size_t prefix = version == 1 ? 10 : 12;
  const size_t total = prefix + dict.size() + 1;
  dict += std::string((64 - total % 64) % 64, ' ') + "\n";
  std::string out = "\x93NUMPY";
  out.push_back(static_cast<char>(version));
  out.push_back(0);
  PutLE(out, dict.size(), version == 1 ? 2 : 4);
  return out + dict;
}

/// `values` (C order) encoded as `descr` ('<f8', '<f4', '<i8', '<i4', '<u4', '<u8', '|u1'
/// or '|b1'), in Fortran (column-major) order when `fortran_order`.
inline std::string NpyDataBytes(const std::string& descr, const std::vector<int64_t>& shape,
                                const std::vector<double>& values, bool fortran_order) {
  std::vector<double> ordered = values;
  if (fortran_order && shape.size() >= 2) {  // element at C-order multi-index i goes to Fortran offset sum i_k s_k
    std::vector<int64_t> index(shape.size(), 0);
    for (size_t c = 0; c < values.size(); ++c) {
      int64_t f = 0, stride = 1;
      for (size_t k = 0; k < shape.size(); ++k) f += index[k] * stride, stride *= shape[k];
      ordered[static_cast<size_t>(f)] = values[c];
      for (size_t k = shape.size(); k-- > 0;) {
        if (++index[k] < shape[k]) break;
        index[k] = 0;
      }
    }
  }
  std::string out;
  for (double v : ordered) {
    if (descr == "<f8") {
      uint64_t bits;
      std::memcpy(&bits, &v, 8);
      PutLE(out, bits, 8);
    } else if (descr == "<f4") {
      const float f = static_cast<float>(v);
      uint32_t bits;
      std::memcpy(&bits, &f, 4);
      PutLE(out, bits, 4);
    } else if (descr == "<i8" || descr == "<u8") {
      PutLE(out, descr == "<i8" ? static_cast<uint64_t>(static_cast<int64_t>(v)) : static_cast<uint64_t>(v), 8);
    } else if (descr == "<i4") {
      PutLE(out, static_cast<uint32_t>(static_cast<int32_t>(v)), 4);
    } else if (descr == "<u4") {
      PutLE(out, static_cast<uint32_t>(v), 4);
    } else if (descr == "|u1" || descr == "|b1") {
      PutLE(out, static_cast<uint8_t>(v), 1);
    } else {
      throw std::invalid_argument("NpyDataBytes: unsupported test dtype " + descr);
    }
  }
  return out;
}

/// A whole .npy file: header and data.
inline std::string NpyBytes(const std::string& descr, const std::vector<int64_t>& shape,
                            const std::vector<double>& values, bool fortran_order = false, int version = 1) {
  return NpyHeaderBytes(descr, shape, fortran_order, version) + NpyDataBytes(descr, shape, values, fortran_order);
}

/// zlib's raw deflate (no zlib header, windowBits -15), as zipfile's ZIP_DEFLATED writes.
inline std::string RawDeflate(const std::string& data) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("deflateInit2 failed");
  }
  std::string out(deflateBound(&z, data.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("deflate failed");
  return out;
}

/// Builds an .npz archive in memory.
class NpzWriter {
 public:
  struct Options {
    bool deflate = false;         ///< savez_compressed (method 8) instead of savez (stored)
    bool zip64_central = false;   ///< zip64 extras with sizes and offset in the central directory too
    bool zip64_end_record = false;  ///< a zip64 end record and locator before the end record
  };

  /// Adds array `name` (".npy" is appended), `values` in C order.
  NpzWriter& Add(const std::string& name, const std::string& descr, const std::vector<int64_t>& shape,
                 const std::vector<double>& values, bool fortran_order = false) {
    return AddRaw(name + ".npy", NpyBytes(descr, shape, values, fortran_order));
  }
  /// Adds an entry with the given name and content (e.g. a hand-made .npy).
  NpzWriter& AddRaw(const std::string& archive_name, std::string content) {
    entries_.emplace_back(archive_name, std::move(content));
    return *this;
  }

  /// The archive's bytes.
  std::string Bytes(const Options& options) const {
    std::string out, central;
    for (const auto& [name, data] : entries_) {
      const uint32_t crc = crc32(0, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size()));
      const std::string stored = options.deflate ? RawDeflate(data) : data;
      const uint64_t offset = out.size();
      const uint16_t method = options.deflate ? 8 : 0;
      PutLE(out, 0x04034b50, 4);
      PutLE(out, 45, 2);  // version needed: zip64
      PutLE(out, 0, 2);   // flags
      PutLE(out, method, 2);
      PutLE(out, 0, 2);     // time
      PutLE(out, 0x21, 2);  // date: 1980-01-01
      PutLE(out, crc, 4);
      PutLE(out, 0xFFFFFFFF, 4);  // compressed size: in the zip64 extra
      PutLE(out, 0xFFFFFFFF, 4);  // uncompressed size: in the zip64 extra
      PutLE(out, name.size(), 2);
      PutLE(out, 20, 2);
      out += name;
      PutLE(out, 0x0001, 2);
      PutLE(out, 16, 2);
      PutLE(out, data.size(), 8);
      PutLE(out, stored.size(), 8);
      out += stored;

      const bool z64 = options.zip64_central;
      PutLE(central, 0x02014b50, 4);
      PutLE(central, 45 | (3 << 8), 2);  // made by: Unix, 4.5
      PutLE(central, 45, 2);
      PutLE(central, 0, 2);
      PutLE(central, method, 2);
      PutLE(central, 0, 2);
      PutLE(central, 0x21, 2);
      PutLE(central, crc, 4);
      PutLE(central, z64 ? 0xFFFFFFFF : stored.size(), 4);
      PutLE(central, z64 ? 0xFFFFFFFF : data.size(), 4);
      PutLE(central, name.size(), 2);
      PutLE(central, z64 ? 28 : 0, 2);
      PutLE(central, 0, 2);  // comment
      PutLE(central, 0, 2);  // disk
      PutLE(central, 0, 2);  // internal attributes
      PutLE(central, 0x81800000u, 4);  // external attributes: a regular file, 0600
      PutLE(central, z64 ? 0xFFFFFFFF : offset, 4);
      central += name;
      if (z64) {  // uncompressed, compressed, offset: the saturated fields, in this order
        PutLE(central, 0x0001, 2);
        PutLE(central, 24, 2);
        PutLE(central, data.size(), 8);
        PutLE(central, stored.size(), 8);
        PutLE(central, offset, 8);
      }
    }
    const uint64_t cd_offset = out.size();
    out += central;
    const uint64_t n = entries_.size();
    if (options.zip64_end_record) {
      const uint64_t z64_offset = out.size();
      PutLE(out, 0x06064b50, 4);
      PutLE(out, 44, 8);  // size of the rest of the record
      PutLE(out, 45, 2);
      PutLE(out, 45, 2);
      PutLE(out, 0, 4);
      PutLE(out, 0, 4);
      PutLE(out, n, 8);
      PutLE(out, n, 8);
      PutLE(out, central.size(), 8);
      PutLE(out, cd_offset, 8);
      PutLE(out, 0x07064b50, 4);
      PutLE(out, 0, 4);
      PutLE(out, z64_offset, 8);
      PutLE(out, 1, 4);
    }
    const bool z64 = options.zip64_end_record;
    PutLE(out, 0x06054b50, 4);
    PutLE(out, 0, 2);
    PutLE(out, 0, 2);
    PutLE(out, z64 ? 0xFFFF : n, 2);
    PutLE(out, z64 ? 0xFFFF : n, 2);
    PutLE(out, z64 ? 0xFFFFFFFF : central.size(), 4);
    PutLE(out, z64 ? 0xFFFFFFFF : cd_offset, 4);
    PutLE(out, 0, 2);  // comment
    return out;
  }

  /// Writes the archive to `path`.
  void Write(const std::string& path, const Options& options) const {
    std::ofstream(path, std::ios::binary) << Bytes(options);
  }

 private:
  std::vector<std::pair<std::string, std::string>> entries_;
};

}  // namespace tcap::testing_npz
