#pragma once
/// @file Positioned reads of a recording and the framing of its records: the part of the
/// reader that decides whether the bytes at an offset are a whole record, a cut one or a
/// corrupt one. Used by RecordingReader for both the index and the sequential scan.

#include <cstddef>
#include <cstdint>
#include <string>

#include "idl/proto/recording.pb.h"

namespace tcap {

/// What the bytes at an offset are.
enum class Framing {
  kEnd,        ///< the offset is the end of the file
  kWhole,      ///< a whole record that parses
  kTruncated,  ///< the file ends inside the record (a cut, not damage)
  kCorrupt,    ///< the bytes cannot be a record: damage a cut cannot explain
};

/// A recording opened for positioned reads (pread: no shared file position, so each reader
/// call can use its own RecordFile).
class RecordFile {
 public:
  /// @throws IoError naming `path` when it cannot be opened or is not a regular file.
  explicit RecordFile(const std::string& path);
  ~RecordFile();
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;

  /// File size in bytes when opened.
  std::uint64_t size() const { return size_; }

  /// Reads up to `n` bytes at `offset` into `out`; fewer only at the end of the file.
  /// @throws IoError naming the file and offset when the OS reports an error.
  std::size_t ReadAt(std::uint64_t offset, std::size_t n, char* out) const;

  /// Frames and parses the record at `offset` (varint32 byte count, then a Record). A byte
  /// count over kMaxSampleRecordBytes for anything but the index is kCorrupt, even when
  /// the file ends before it. `*end`
  /// is the offset just past it as its byte count says (on kCorrupt too, where the count
  /// could be read; `offset` + 1 otherwise); on kTruncated or kCorrupt, `*why` says what
  /// is wrong, for an error or warning message.
  Framing Read(std::uint64_t offset, recording::Record* record, std::string* why, std::uint64_t* end);

  /// The file size without its trailing zero bytes. A file system may leave zeros in the
  /// blocks it allocated but had not written when the power went: a record that runs into
  /// such a tail is a cut, not damage.
  std::uint64_t EndOfData() const;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string buffer_;  // reused for every record's bytes
};

}  // namespace tcap
