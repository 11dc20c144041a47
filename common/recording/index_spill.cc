#include "common/recording/index_spill.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/io/io_error.h"

namespace tcap {
namespace {

constexpr std::size_t kEntryBytes = 17;  // frame id (8), kind (1), offset (8), little-endian
constexpr std::size_t kBlockBytes = 64 * 1024;

void PutLe(std::uint64_t v, std::string* out) {
  for (int i = 0; i < 8; ++i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::uint64_t GetLe(const char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

}  // namespace

IndexSpill::~IndexSpill() { Discard(); }

void IndexSpill::Open(const std::string& recording_path) {
  Discard();
  path_ = recording_path + ".index-part";
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path_ + ": cannot create the recording's index side file: " + std::strerror(errno));
  block_.clear();
  block_.reserve(kBlockBytes);
}

void IndexSpill::Add(std::int64_t frame_id, IndexedKind kind, std::uint64_t offset) {
  PutLe(static_cast<std::uint64_t>(frame_id), &block_);
  block_.push_back(static_cast<char>(kind));
  PutLe(offset, &block_);
  if (block_.size() + kEntryBytes > kBlockBytes) Flush();
}

void IndexSpill::Flush() {
  const char* p = block_.data();
  std::size_t left = block_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError(path_ + ": write failed: " + (n < 0 ? std::strerror(errno) : "no progress"));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  block_.clear();
}

std::map<std::int64_t, FrameOffsets> IndexSpill::Collect() {
  Flush();
  std::map<std::int64_t, FrameOffsets> index;
  if (::lseek(fd_, 0, SEEK_SET) != 0) throw IoError(path_ + ": cannot rewind: " + std::strerror(errno));
  std::string buffer(kBlockBytes - kBlockBytes % kEntryBytes, '\0');
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError(path_ + ": read failed: " + std::strerror(errno));
    if (n == 0) break;
    if (static_cast<std::size_t>(n) % kEntryBytes != 0)
      throw IoError(path_ + ": " + std::to_string(n) + " bytes read back, not whole entries");
    for (std::size_t at = 0; at < static_cast<std::size_t>(n); at += kEntryBytes) {
      const char* e = buffer.data() + at;
      FrameOffsets& frame = index[static_cast<std::int64_t>(GetLe(e))];
      const std::uint64_t offset = GetLe(e + 9);
      switch (static_cast<IndexedKind>(e[8])) {
        case IndexedKind::kDetections: frame.detections.push_back(offset); break;
        case IndexedKind::kSkeletons: frame.skeletons.push_back(offset); break;
        case IndexedKind::kParts: frame.parts.push_back(offset); break;
      }
    }
  }
  return index;
}

void IndexSpill::Discard() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
  block_.clear();
}

}  // namespace tcap
