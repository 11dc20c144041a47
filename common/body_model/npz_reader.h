#pragma once
/// @file A reader for NumPy's .npz archives: a zip file holding one .npy array per entry, as
/// written by numpy.savez / savez_compressed (the format of the official SMPL-X model files).
///
/// Zip side (PKWARE APPNOTE 6.3): the end-of-central-directory record, the zip64 end record
/// and its locator, and the zip64 extended-information extra field (tag 0x0001) in central
/// and local headers: numpy opens every entry with force_zip64=True, so the local headers
/// hold 0xFFFFFFFF sizes and the real ones in that extra field. Entries are stored (method 0)
/// or deflated (method 8, raw deflate inflated with zlib); their CRC-32 is checked.
///
/// .npy side (NumPy's "NEP 1" format, versions 1.0, 2.0 and 3.0): the magic, the header
/// dict ('descr', 'fortran_order', 'shape'), then the raw data. Numeric dtypes are converted
/// to double: little-endian ('<') or byte-order-free ('|') f4, f8, i1, i2, i4, i8, u1, u2,
/// u4, u8 and b1. Object arrays ('|O', pickled Python objects), strings and structured
/// dtypes are listed but only reported as unsupported when asked for.
///
/// Every error is an IoError naming the file and, where one is concerned, the entry, e.g.
/// "model.npz: entry 'shapedirs.npy': unsupported dtype '>f8' (...)".

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/io/io_error.h"

namespace tcap {

/// An n-dimensional numeric array read from a .npy entry, converted to double.
struct NpyArray {
  std::vector<int64_t> shape;  ///< dimensions, outermost first; empty for a 0-d (scalar) array
  std::vector<double> values;  ///< the product of `shape` values, in C (row-major) order
  std::string dtype;           ///< the entry's dtype as written, e.g. "<f8"

  /// Number of values (the product of `shape`, 1 for a scalar).
  int64_t size() const { return static_cast<int64_t>(values.size()); }
};

/// The header of a .npy entry, readable without its data.
struct NpyHeader {
  std::string dtype;              ///< 'descr' as written ("<f8", "|O", or a structured list)
  bool fortran_order = false;     ///< whether the data is stored column-major
  std::vector<int64_t> shape;     ///< dimensions, outermost first
  bool supported = false;         ///< whether Get()/Load() can convert this dtype
};

/// "(10475, 3)"-style text of a shape ("()" for a scalar, "(5,)" for one dimension), as numpy prints it.
std::string NpyShapeString(const std::vector<int64_t>& shape);

/// An opened .npz archive. Read() parses the zip directory and checks that every entry lies
/// inside the file; array data is read from the file (and inflated) only when asked for, so
/// entries nobody reads cost nothing. Const methods are safe to call from several threads.
class NpzFile {
 public:
  /// Opens `path` and reads its zip directory.
  /// @throws IoError when the file is missing or unreadable, is not a zip archive (a
  /// pickle or a bare .npy gets its own message), is truncated, multi-part or encrypted, or
  /// uses a compression method other than stored/deflate.
  static NpzFile Read(const std::string& path);

  NpzFile(NpzFile&&) noexcept;
  NpzFile& operator=(NpzFile&&) noexcept;
  ~NpzFile();

  /// The path the archive was read from (used in every error message).
  const std::string& path() const { return path_; }
  /// Whether the archive holds an array called `name` (the entry name without ".npy").
  bool Has(const std::string& name) const;
  /// The array names in archive order, without ".npy" (entries not ending in ".npy" keep their full name).
  std::vector<std::string> Names() const;
  /// Parses only the header of `name`.
  /// @throws IoError when `name` is missing or its header is malformed.
  NpyHeader Header(const std::string& name) const;
  /// The array `name`, read on first use and cached for the lifetime of this object.
  /// @throws IoError when `name` is missing, malformed, truncated, fails its CRC, or has an
  /// unsupported dtype.
  const NpyArray& Get(const std::string& name) const;
  /// Like Get(), but reads the array afresh and does not cache it: for large arrays a caller
  /// converts once and then drops.
  NpyArray Load(const std::string& name) const;

  /// One zip entry as the central directory describes it (public for the implementation's helpers).
  struct Entry {
    std::string archive_name;  ///< name inside the zip, e.g. "shapedirs.npy"
    uint16_t method = 0;       ///< 0 stored, 8 deflate
    uint32_t crc32 = 0;
    uint64_t compressed_size = 0;
    uint64_t uncompressed_size = 0;
    uint64_t data_offset = 0;  ///< where the (compressed) data starts in the file
  };

 private:
  struct Cache;
  NpzFile() = default;
  const Entry& Find(const std::string& name) const;

  std::string path_;
  std::vector<std::string> names_;  // parallel to entries_
  std::vector<Entry> entries_;
  std::map<std::string, size_t> index_;
  std::unique_ptr<Cache> cache_;
};

}  // namespace tcap
