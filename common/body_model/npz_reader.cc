#include "common/body_model/npz_reader.h"

#include "common/body_model/npy_format.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>

namespace tcap {

static_assert(std::endian::native == std::endian::little, "the .npy conversion assumes a little-endian host");

using npy::Convert;
using npy::DType;
using npy::FailEntry;
using npy::FortranToC;
using npy::ParseDType;
using npy::ParseHeaderDict;

namespace {

constexpr uint32_t kLocalHeaderSignature = 0x04034b50;
constexpr uint32_t kCentralHeaderSignature = 0x02014b50;
constexpr uint32_t kEndSignature = 0x06054b50;
constexpr uint32_t kZip64EndSignature = 0x06064b50;
constexpr uint32_t kZip64LocatorSignature = 0x07064b50;
constexpr uint32_t kSaturated32 = 0xFFFFFFFF;
constexpr size_t kChunkBytes = 1 << 20;

uint16_t U16(const unsigned char* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t U32(const unsigned char* p) { return U16(p) | (static_cast<uint32_t>(U16(p + 2)) << 16); }
uint64_t U64(const unsigned char* p) { return U32(p) | (static_cast<uint64_t>(U32(p + 4)) << 32); }

[[noreturn]] void Fail(const std::string& path, const std::string& what) { throw IoError(path + ": " + what); }
/// A binary input file with exact, bounds-checked reads; every failure names the file.
class InputFile {
 public:
  explicit InputFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) Fail(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) Fail(path, "is a directory, expected an .npz file");
    in_.open(path, std::ios::binary);
    if (!in_) Fail(path, "cannot be opened for reading (check its permissions)");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<uint64_t>(in_.tellg());
  }
  uint64_t size() const { return size_; }
  /// Reads exactly `n` bytes at `offset`; `what` names the part for the truncation message.
  void ReadAt(uint64_t offset, void* dst, size_t n, const std::string& what) {
    if (offset > size_ || n > size_ - offset) Fail(path_, what + " lies beyond the end of the file (truncated?)");
    Seek(offset);
    Read(dst, n, what);
  }
  void Seek(uint64_t offset) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset));
  }
  void Read(void* dst, size_t n, const std::string& what) {
    in_.read(static_cast<char*>(dst), static_cast<std::streamsize>(n));
    if (static_cast<size_t>(in_.gcount()) != n) Fail(path_, what + " is truncated");
  }

 private:
  std::string path_;
  std::ifstream in_;
  uint64_t size_ = 0;
};

/// Replaces the saturated (0xFFFFFFFF) sizes and offset with the values of the zip64 extra
/// field (tag 0x0001) in `extra`, which lists exactly the saturated ones, in this order.
void ApplyZip64Extra(const std::vector<unsigned char>& extra, uint64_t* uncompressed, uint64_t* compressed,
                     uint64_t* offset, const std::string& path, const std::string& entry) {
  size_t pos = 0;
  while (pos + 4 <= extra.size()) {
    const uint16_t tag = U16(&extra[pos]);
    const size_t size = U16(&extra[pos + 2]);
    if (pos + 4 + size > extra.size()) FailEntry(path, entry, "malformed extra field (runs past its end)");
    if (tag == 0x0001) {
      size_t q = pos + 4;
      auto take = [&](uint64_t* field) {
        if (field == nullptr || *field != kSaturated32) return;
        if (q + 8 > pos + 4 + size) FailEntry(path, entry, "zip64 extra field is too short for its saturated fields");
        *field = U64(&extra[q]);
        q += 8;
      };
      take(uncompressed);
      take(compressed);
      take(offset);
    }
    pos += 4 + size;
  }
  for (const uint64_t* field : {uncompressed, compressed, offset}) {
    if (field && *field == kSaturated32) FailEntry(path, entry, "size/offset 0xFFFFFFFF but no zip64 extra field");
  }
}

/// What a file that is not a zip archive most likely is, for the error message.
std::string NotZipMessage(InputFile& file) {
  unsigned char head[6] = {0, 0, 0, 0, 0, 0};
  if (file.size() >= 6) file.ReadAt(0, head, 6, "file start");
  if (head[0] == 0x80 && head[1] >= 2 && head[1] <= 5) {
    return "is a Python pickle, not an .npz archive; convert it to .npz with numpy (np.savez) first";
  }
  if (std::memcmp(head, "\x93NUMPY", 6) == 0) return "is a single .npy array, not an .npz archive";
  if (head[0] == 'P' && head[1] == 'K') return "is a truncated zip archive: no end-of-central-directory record";
  return "is not an .npz (zip) archive, or is truncated: no end-of-central-directory record";
}

/// The directory of an archive: where the central directory lies and how many entries it has.
struct Directory {
  uint64_t entries = 0, offset = 0, size = 0;
};

Directory ReadEndRecords(InputFile& file, const std::string& path) {
  const uint64_t tail_size = std::min<uint64_t>(file.size(), 22 + 0xFFFF);
  if (tail_size < 22) Fail(path, NotZipMessage(file));
  std::vector<unsigned char> tail(tail_size);
  const uint64_t tail_start = file.size() - tail_size;
  file.ReadAt(tail_start, tail.data(), tail.size(), "end of central directory");
  size_t end = std::string::npos;
  for (size_t pos = tail_size - 22 + 1; pos-- > 0;) {
    if (U32(&tail[pos]) == kEndSignature && pos + 22 + U16(&tail[pos + 20]) <= tail_size) {
      end = pos;
      break;
    }
  }
  if (end == std::string::npos) Fail(path, NotZipMessage(file));
  const unsigned char* e = &tail[end];
  if (U16(e + 4) != 0 || U16(e + 6) != 0) Fail(path, "multi-part zip archives are not supported");
  Directory dir{U16(e + 10), U32(e + 16), U32(e + 12)};
  const uint64_t end_offset = tail_start + end;
  unsigned char locator[20];
  if (end_offset >= 20) {
    file.ReadAt(end_offset - 20, locator, 20, "zip64 end locator");
    if (U32(locator) == kZip64LocatorSignature) {
      unsigned char z[56];
      file.ReadAt(U64(locator + 8), z, 56, "zip64 end of central directory record");
      if (U32(z) != kZip64EndSignature) Fail(path, "zip64 locator points to no zip64 end record (corrupt archive)");
      return Directory{U64(z + 32), U64(z + 48), U64(z + 40)};
    }
  }
  if (dir.entries == 0xFFFF || dir.offset == kSaturated32 || dir.size == kSaturated32) {
    Fail(path, "end record needs a zip64 end record, but the archive has none (corrupt archive)");
  }
  return dir;
}

/// Sequential reader of one entry's uncompressed bytes: reads stored data straight from the
/// file, inflates deflated data in chunks, and checks size and CRC-32 at the end.
class EntryReader {
 public:
  EntryReader(const std::string& path, const NpzFile::Entry& entry) : path_(path), entry_(entry), file_(path) {
    file_.Seek(entry.data_offset);
    compressed_left_ = entry.compressed_size;
    if (entry.method == 8) {
      if (inflateInit2(&z_, -15) != Z_OK) FailEntry(path_, entry_.archive_name, "zlib inflateInit2 failed");
      inflating_ = true;
      input_.resize(kChunkBytes);
    }
  }
  ~EntryReader() {
    if (inflating_) inflateEnd(&z_);
  }
  EntryReader(const EntryReader&) = delete;
  EntryReader& operator=(const EntryReader&) = delete;

  uint64_t remaining() const { return entry_.uncompressed_size - produced_; }

  /// Reads exactly `n` bytes; `what` names them in the truncation message.
  void Read(void* dst, size_t n, const std::string& what) {
    if (n == 0) return;  // (crc32_z of a null buffer would reset the CRC)
    if (n > remaining()) Fail(what + " is truncated: needs " + std::to_string(n) + " more bytes, entry has " +
                              std::to_string(remaining()));
    auto* out = static_cast<unsigned char*>(dst);
    if (!inflating_) {
      file_.Read(out, n, "entry '" + entry_.archive_name + "' (" + what + ")");
    } else {
      size_t left = n;
      while (left > 0) {
        if (z_.avail_in == 0 && compressed_left_ > 0) {
          const size_t k = static_cast<size_t>(std::min<uint64_t>(input_.size(), compressed_left_));
          file_.Read(input_.data(), k, "entry '" + entry_.archive_name + "' (compressed data)");
          z_.next_in = input_.data();
          z_.avail_in = static_cast<uInt>(k);
          compressed_left_ -= k;
        }
        const uInt chunk = static_cast<uInt>(std::min<size_t>(left, 1u << 30));
        z_.next_out = out + (n - left);
        z_.avail_out = chunk;
        const int rc = inflate(&z_, Z_NO_FLUSH);
        left -= chunk - z_.avail_out;
        if (rc == Z_STREAM_END && left > 0) Fail("deflate stream ends before " + what);
        if (rc == Z_BUF_ERROR && z_.avail_in == 0 && compressed_left_ == 0) Fail("compressed data ends early");
        if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
          Fail(std::string("corrupt deflate data (zlib: ") + (z_.msg ? z_.msg : "error") + ")");
        }
      }
    }
    crc_ = crc32_z(crc_, out, n);
    produced_ += n;
  }

  /// Checks that everything was read and the CRC-32 matches the central directory's.
  void Finish() {
    if (remaining() != 0) Fail("has " + std::to_string(remaining()) + " bytes after the array data");
    if (crc_ != entry_.crc32) Fail("CRC-32 mismatch (the file is corrupt)");
  }

  [[noreturn]] void Fail(const std::string& what) const { FailEntry(path_, entry_.archive_name, what); }

 private:
  const std::string& path_;
  const NpzFile::Entry& entry_;
  InputFile file_;
  uint64_t compressed_left_ = 0;
  uint64_t produced_ = 0;
  uLong crc_ = 0;
  z_stream z_{};
  bool inflating_ = false;
  std::vector<unsigned char> input_;
};

NpyHeader ReadHeader(EntryReader& reader, const std::string& path, const std::string& entry) {
  unsigned char start[8];
  reader.Read(start, 8, ".npy magic");
  if (std::memcmp(start, "\x93NUMPY", 6) != 0) reader.Fail("not a .npy array (bad magic)");
  const int major = start[6];
  if (major < 1 || major > 3) {
    reader.Fail("unsupported .npy version " + std::to_string(major) + "." + std::to_string(start[7]) +
                " (supported: 1.0, 2.0, 3.0)");
  }
  unsigned char length_bytes[4] = {0, 0, 0, 0};
  reader.Read(length_bytes, major == 1 ? 2 : 4, ".npy header length");
  const uint64_t length = major == 1 ? U16(length_bytes) : U32(length_bytes);
  if (length > reader.remaining()) reader.Fail(".npy header is truncated");
  std::string text(length, '\0');
  reader.Read(text.data(), length, ".npy header");
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\0')) text.pop_back();
  NpyHeader header = ParseHeaderDict(text, path, entry);
  DType type;
  std::string why;
  header.supported = ParseDType(header.dtype, &type, &why);
  return header;
}

}  // namespace

std::string NpyShapeString(const std::vector<int64_t>& shape) {
  std::string out = "(";
  for (size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

struct NpzFile::Cache {
  std::mutex mutex;
  std::map<std::string, NpyArray> arrays;
};

NpzFile::NpzFile(NpzFile&&) noexcept = default;
NpzFile& NpzFile::operator=(NpzFile&&) noexcept = default;
NpzFile::~NpzFile() = default;

NpzFile NpzFile::Read(const std::string& path) {
  InputFile file(path);
  const Directory dir = ReadEndRecords(file, path);
  if (dir.offset > file.size() || dir.size > file.size() - dir.offset) {
    Fail(path, "central directory lies beyond the end of the file (truncated?)");
  }
  std::vector<unsigned char> cd(static_cast<size_t>(dir.size));
  file.ReadAt(dir.offset, cd.data(), cd.size(), "central directory");

  NpzFile npz;
  npz.path_ = path;
  npz.cache_ = std::make_unique<Cache>();
  size_t pos = 0;
  for (uint64_t i = 0; i < dir.entries; ++i) {
    if (pos + 46 > cd.size() || U32(&cd[pos]) != kCentralHeaderSignature) {
      Fail(path, "central directory entry " + std::to_string(i) + " is malformed (corrupt archive)");
    }
    const unsigned char* h = &cd[pos];
    const size_t name_len = U16(h + 28), extra_len = U16(h + 30), comment_len = U16(h + 32);
    if (pos + 46 + name_len + extra_len + comment_len > cd.size()) Fail(path, "central directory is truncated");
    Entry e;
    e.archive_name.assign(reinterpret_cast<const char*>(h + 46), name_len);
    const uint16_t flags = U16(h + 8);
    e.method = U16(h + 10);
    e.crc32 = U32(h + 16);
    e.compressed_size = U32(h + 20);
    e.uncompressed_size = U32(h + 24);
    uint64_t local_offset = U32(h + 42);
    const std::vector<unsigned char> extra(h + 46 + name_len, h + 46 + name_len + extra_len);
    ApplyZip64Extra(extra, &e.uncompressed_size, &e.compressed_size, &local_offset, path, e.archive_name);
    pos += 46 + name_len + extra_len + comment_len;
    if (flags & 0x1) FailEntry(path, e.archive_name, "is encrypted; encrypted archives are not supported");
    if (e.method != 0 && e.method != 8) {
      FailEntry(path, e.archive_name, "unsupported compression method " + std::to_string(e.method) +
                                          " (only stored and deflate, as numpy writes)");
    }
    if (e.method == 0 && e.compressed_size != e.uncompressed_size) {
      FailEntry(path, e.archive_name, "stored entry with different compressed and uncompressed sizes (corrupt)");
    }

    unsigned char local[30];
    file.ReadAt(local_offset, local, 30, "local header of entry '" + e.archive_name + "'");
    if (U32(local) != kLocalHeaderSignature) FailEntry(path, e.archive_name, "bad local header signature (corrupt)");
    const size_t local_name_len = U16(local + 26), local_extra_len = U16(local + 28);
    std::vector<unsigned char> local_name_extra(local_name_len + local_extra_len);
    file.ReadAt(local_offset + 30, local_name_extra.data(), local_name_extra.size(),
                "local header of entry '" + e.archive_name + "'");
    if (std::string(local_name_extra.begin(), local_name_extra.begin() + local_name_len) != e.archive_name) {
      FailEntry(path, e.archive_name, "local header names a different file (corrupt)");
    }
    if (!(U16(local + 6) & 0x8)) {  // sizes are in the local header, not in a data descriptor
      uint64_t local_uncompressed = U32(local + 22), local_compressed = U32(local + 18);
      ApplyZip64Extra(std::vector<unsigned char>(local_name_extra.begin() + local_name_len, local_name_extra.end()),
                      &local_uncompressed, &local_compressed, nullptr, path, e.archive_name);
      if (local_uncompressed != e.uncompressed_size || local_compressed != e.compressed_size) {
        FailEntry(path, e.archive_name, "local header and central directory disagree on its size (corrupt)");
      }
    }
    e.data_offset = local_offset + 30 + local_name_len + local_extra_len;
    if (e.data_offset > file.size() || e.compressed_size > file.size() - e.data_offset) {
      FailEntry(path, e.archive_name, "data lies beyond the end of the file (truncated)");
    }
    if (e.archive_name.empty() || e.archive_name.back() == '/') continue;  // a folder
    std::string name = e.archive_name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".npy") == 0) name.resize(name.size() - 4);
    if (npz.index_.count(name)) continue;  // duplicate: the first wins
    npz.index_[name] = npz.entries_.size();
    npz.names_.push_back(name);
    npz.entries_.push_back(std::move(e));
  }
  return npz;
}

bool NpzFile::Has(const std::string& name) const { return index_.count(name) > 0; }

std::vector<std::string> NpzFile::Names() const { return names_; }

const NpzFile::Entry& NpzFile::Find(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) FailEntry(path_, name + ".npy", "no such array in the archive");
  return entries_[it->second];
}

NpyHeader NpzFile::Header(const std::string& name) const {
  const Entry& e = Find(name);
  EntryReader reader(path_, e);
  return ReadHeader(reader, path_, e.archive_name);
}

NpyArray NpzFile::Load(const std::string& name) const {
  const Entry& e = Find(name);
  EntryReader reader(path_, e);
  const NpyHeader header = ReadHeader(reader, path_, e.archive_name);
  DType type;
  std::string why;
  if (!ParseDType(header.dtype, &type, &why)) reader.Fail(why);

  uint64_t count = 1;
  for (int64_t d : header.shape) {
    if (d != 0 && count > std::numeric_limits<uint64_t>::max() / 8 / static_cast<uint64_t>(d)) {
      reader.Fail("shape " + NpyShapeString(header.shape) + " is too large");
    }
    count *= static_cast<uint64_t>(d);
  }
  const uint64_t bytes = count * static_cast<uint64_t>(type.size);
  if (bytes != reader.remaining()) {
    reader.Fail(std::string(bytes > reader.remaining() ? "truncated: " : "") + "shape " +
                NpyShapeString(header.shape) + " of '" + header.dtype + "' needs " + std::to_string(bytes) +
                " data bytes, the entry has " + std::to_string(reader.remaining()));
  }

  NpyArray array;
  array.shape = header.shape;
  array.dtype = header.dtype;
  array.values.resize(static_cast<size_t>(count));
  if (type.kind == 'f' && type.size == 8) {
    reader.Read(array.values.data(), static_cast<size_t>(bytes), "array data");
  } else {
    std::vector<unsigned char> chunk(kChunkBytes);
    const size_t per_chunk = kChunkBytes / static_cast<size_t>(type.size);
    for (size_t done = 0; done < array.values.size();) {
      const size_t n = std::min(per_chunk, array.values.size() - done);
      reader.Read(chunk.data(), n * static_cast<size_t>(type.size), "array data");
      Convert(chunk.data(), n, type, array.values.data() + done);
      done += n;
    }
  }
  reader.Finish();
  if (header.fortran_order && array.shape.size() >= 2) array.values = FortranToC(array.values, array.shape);
  return array;
}

const NpyArray& NpzFile::Get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  auto it = cache_->arrays.find(name);
  if (it == cache_->arrays.end()) it = cache_->arrays.emplace(name, Load(name)).first;  // map nodes never move
  return it->second;
}

}  // namespace tcap
