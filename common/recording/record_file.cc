#include "common/recording/record_file.h"

#include <fcntl.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/unknown_field_set.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/io/io_error.h"
#include "common/recording/recording_format.h"

namespace tcap {

RecordFile::RecordFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw IoError(path + ": cannot open the recording: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw IoError(path + ": not a regular file");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

RecordFile::~RecordFile() { ::close(fd_); }

std::size_t RecordFile::ReadAt(std::uint64_t offset, std::size_t n, char* out) const {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t r = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      throw IoError(path_ + ": read failed at byte " + std::to_string(offset + done) + ": " + std::strerror(errno));
    }
    if (r == 0) break;
    done += static_cast<std::size_t>(r);
  }
  return done;
}

Framing RecordFile::Read(std::uint64_t offset, recording::Record* record, std::string* why, std::uint64_t* end) {
  if (offset >= size_) return Framing::kEnd;
  const std::uint64_t avail = size_ - offset;
  *end = offset + 1;
  char head[10];  // the longest varint protobuf accepts
  const std::size_t n = ReadAt(offset, static_cast<std::size_t>(std::min<std::uint64_t>(sizeof head, avail)), head);
  google::protobuf::io::CodedInputStream prefix(reinterpret_cast<const std::uint8_t*>(head), static_cast<int>(n));
  std::uint32_t length = 0;
  if (!prefix.ReadVarint32(&length)) {
    // Every byte still announcing another one, and fewer than a varint may have: the cut
    // fell inside the byte count.
    const bool cut = n < sizeof head && std::all_of(head, head + n, [](char c) { return (c & 0x80) != 0; });
    *why = cut ? "the byte count is cut" : "the byte count is not a valid varint";
    return cut ? Framing::kTruncated : Framing::kCorrupt;
  }
  const auto prefix_bytes = static_cast<std::uint64_t>(prefix.CurrentPosition());
  *end = offset + prefix_bytes + length;
  if (length > kMaxRecordBytes) {
    *why = "its byte count " + std::to_string(length) + " exceeds the " + std::to_string(kMaxRecordBytes >> 20) +
           " MiB limit of a record (corrupt length)";
    return Framing::kCorrupt;
  }
  // Only the index, the last record, may exceed a sample's size: a longer "sample" that runs
  // past the end is a corrupt length in the middle of the file, not the cut last record.
  constexpr char kIndexTag = (4 << 3) | 2;  // Record.index: field 4, length-delimited
  if (length > kMaxSampleRecordBytes && prefix_bytes < avail) {
    char tag = 0;
    ReadAt(offset + prefix_bytes, 1, &tag);
    if (tag != kIndexTag) {
      *why = "its byte count " + std::to_string(length) + " exceeds the " + std::to_string(kMaxSampleRecordBytes >> 20) +
             " MiB limit of a sample record (corrupt length)";
      return Framing::kCorrupt;
    }
  }
  if (prefix_bytes + length > avail) {
    *why =
        "it needs " + std::to_string(prefix_bytes + length) + " bytes, the file has " + std::to_string(avail) + " left";
    return Framing::kTruncated;
  }
  buffer_.resize(length);
  ReadAt(offset + prefix_bytes, length, buffer_.data());
  if (!record->ParseFromString(buffer_)) {
    *why = "its " + std::to_string(length) + " bytes do not parse as a Record (corrupt data or length)";
    return Framing::kCorrupt;
  }
  // A Record has exactly one field, its body. Anything else means the byte count took in
  // bytes of a neighbouring record, or a record type this format version does not define.
  // (A shorter byte count cannot slip through: it cuts the body, which then fails to parse.)
  if (record->body_case() == recording::Record::BODY_NOT_SET ||
      record->GetReflection()->GetUnknownFields(*record).field_count() > 0) {
    *why = "its " + std::to_string(length) + " bytes hold no single known record (corrupt length or data)";
    return Framing::kCorrupt;
  }
  return Framing::kWhole;
}

std::uint64_t RecordFile::EndOfData() const {
  char chunk[4096];
  std::uint64_t end = size_;
  while (end > 0) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(sizeof chunk, end));
    ReadAt(end - n, n, chunk);
    for (std::size_t i = n; i > 0; --i) {
      if (chunk[i - 1] != 0) return end - n + i;
    }
    end -= n;
  }
  return 0;
}

}  // namespace tcap
