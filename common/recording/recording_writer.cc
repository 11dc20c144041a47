#include "common/recording/recording_writer.h"

#include <fcntl.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "common/io/io_error.h"
#include "common/recording/recording_format.h"

#ifndef TCAP_VERSION_STRING
#define TCAP_VERSION_STRING "unknown"
#endif

namespace tcap {
namespace {

std::string Errno() { return std::strerror(errno); }

/// Appends `record` to `out` in the file's framing: varint32 byte count, then the message.
void AppendDelimited(const recording::Record& record, std::string* out) {
  const std::size_t size = record.ByteSizeLong();
  // Readers refuse a larger sample as a corrupt length (kMaxSampleRecordBytes).
  const std::uint64_t limit = record.has_index() || record.has_header() ? kMaxRecordBytes : kMaxSampleRecordBytes;
  if (size > limit) {
    throw std::invalid_argument("a recording record of " + std::to_string(size) + " bytes exceeds the " +
                                std::to_string(limit >> 20) + " MiB limit");
  }
  google::protobuf::io::StringOutputStream stream(out);
  if (!google::protobuf::util::SerializeDelimitedToZeroCopyStream(record, &stream)) {
    throw std::invalid_argument("a recording record could not be serialised");
  }
}

/// Makes the new file's directory entry durable too: without it a power cut right after
/// creation can lose the whole file even though its data was synced.
void SyncParentDirectory(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the data itself is synced either way
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const std::vector<Camera>& cameras,
                                 const SkeletonLayout& layout, RecordingWriterOptions options) {
  Open(path, cameras, layout, options);
}

RecordingWriter::~RecordingWriter() {
  try {
    Close();
  } catch (...) {
    // Nothing sensible to do in a destructor; the records already written stay readable.
  }
}

void RecordingWriter::Open(const std::string& path, const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                           RecordingWriterOptions options) {
  std::lock_guard lock(mutex_);
  if (fd_ >= 0) throw std::logic_error("RecordingWriter::Open: " + path_ + " is still open; Close() it first");
  if (cameras.empty()) throw std::invalid_argument("RecordingWriter::Open(" + path + "): the rig has no cameras");
  layout.Validate();

  recording::Record record;
  recording::Header* header = record.mutable_header();
  header->set_format_version(kRecordingFormatVersion);
  header->set_tcap_version(TCAP_VERSION_STRING);
  header->set_layout_name(layout.name);
  LayoutToProto(layout, header->mutable_layout());
  for (const Camera& camera : cameras) CameraToProto(camera, header->mutable_calibration()->add_cameras());
  header->set_creation_time_ns(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
  std::string bytes(kRecordingMagic);
  AppendDelimited(record, &bytes);

  const std::filesystem::path file(path);
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  index_.Open(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string why = Errno();
    index_.Discard();
    throw IoError(path + ": cannot create the recording: " + why);
  }

  path_ = path;
  fd_ = fd;
  failed_ = false;
  options_ = options;
  cameras_ = cameras;
  layout_ = layout;
  offset_ = 0;
  samples_ = 0;
  WriteBytes(bytes);
  SyncParentDirectory(file);
}

void RecordingWriter::RequireOpen(const char* what) const {
  if (fd_ < 0) throw std::logic_error(std::string("RecordingWriter::") + what + ": no recording is open");
  if (failed_) throw IoError(path_ + ": an earlier write failed; the recording accepts no more samples");
}

void RecordingWriter::RequireCamera(int camera_index) const {
  if (camera_index < 0 || camera_index >= static_cast<int>(cameras_.size())) {
    throw std::invalid_argument(path_ + ": camera index " + std::to_string(camera_index) + " is outside the rig of " +
                                std::to_string(cameras_.size()) + " cameras");
  }
}

void RecordingWriter::RequireFrameId(std::int64_t frame_id) const {
  // Readers reject ids outside the range, so writing one would make the file unreadable.
  if (frame_id < 0 || frame_id > kMaxFrameId) {
    throw std::invalid_argument(path_ + ": frame id " + std::to_string(frame_id) + " is outside 0.." +
                                std::to_string(kMaxFrameId));
  }
}

void RecordingWriter::WriteBytes(const std::string& bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed_ = true;
      throw IoError(path_ + ": write failed at byte " + std::to_string(offset_ + (p - bytes.data())) + ": " +
                    (n < 0 ? Errno() : std::string("no progress")));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (options_.sync_every_record && ::fdatasync(fd_) != 0) {
    failed_ = true;
    throw IoError(path_ + ": fdatasync failed: " + Errno());
  }
  offset_ += bytes.size();
}

void RecordingWriter::Append(int camera_index, std::int64_t frame_id, std::int64_t capture_time_ns,
                             std::int64_t send_time_ns, const ViewDetections& detections) {
  std::lock_guard lock(mutex_);
  RequireOpen("Append");
  RequireCamera(camera_index);
  RequireFrameId(frame_id);
  if (const auto error = DetectionsShapeError(detections, layout_)) throw std::invalid_argument(*error);
  recording::Record record;
  recording::BodyDetections* sample = record.mutable_body_detections();
  sample->set_camera_index(static_cast<std::uint32_t>(camera_index));
  sample->set_camera_name(cameras_[camera_index].name());
  sample->set_frame_id(frame_id);
  sample->set_capture_time_ns(capture_time_ns);
  sample->set_send_time_ns(send_time_ns);
  sample->set_layout_name(layout_.name);
  ViewDetectionsToProto(detections, sample);
  buffer_.clear();
  AppendDelimited(record, &buffer_);
  const std::uint64_t at = offset_;
  WriteBytes(buffer_);
  index_.Add(frame_id, IndexedKind::kDetections, at);
  ++samples_;
}

void RecordingWriter::Append(std::int64_t frame_id, std::int64_t capture_time_ns, std::int64_t publish_time_ns,
                             const std::vector<Skeleton3D>& people) {
  std::lock_guard lock(mutex_);
  RequireOpen("Append");
  RequireFrameId(frame_id);
  recording::Record record;
  recording::Skeletons* sample = record.mutable_skeletons();
  sample->set_frame_id(frame_id);
  sample->set_capture_time_ns(capture_time_ns);
  sample->set_publish_time_ns(publish_time_ns);
  for (const Skeleton3D& person : people) SkeletonToProto(person, sample->add_people());
  buffer_.clear();
  AppendDelimited(record, &buffer_);
  const std::uint64_t at = offset_;
  WriteBytes(buffer_);
  index_.Add(frame_id, IndexedKind::kSkeletons, at);
  ++samples_;
}

void RecordingWriter::AppendPartObservations(int camera_index, std::int64_t frame_id, std::int64_t capture_time_ns,
                                             std::int64_t send_time_ns, const std::vector<PartObservation>& parts) {
  std::lock_guard lock(mutex_);
  RequireOpen("AppendPartObservations");
  RequireCamera(camera_index);
  RequireFrameId(frame_id);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string what = path_ + ": part " + std::to_string(i) + " of camera " + std::to_string(camera_index);
    if (parts[i].view != camera_index) {
      throw std::invalid_argument(what + ": view " + std::to_string(parts[i].view) + " is not the camera index");
    }
    if (const auto error = PartShapeError(parts[i])) throw std::invalid_argument(what + ": " + *error);
  }
  recording::Record record;
  recording::PartObservations* sample = record.mutable_part_observations();
  sample->set_camera_index(static_cast<std::uint32_t>(camera_index));
  sample->set_camera_name(cameras_[camera_index].name());
  sample->set_frame_id(frame_id);
  sample->set_capture_time_ns(capture_time_ns);
  sample->set_send_time_ns(send_time_ns);
  sample->mutable_parts()->Reserve(static_cast<int>(parts.size()));
  for (const PartObservation& part : parts) PartObservationToProto(part, sample->add_parts());
  buffer_.clear();
  AppendDelimited(record, &buffer_);
  const std::uint64_t at = offset_;
  WriteBytes(buffer_);
  index_.Add(frame_id, IndexedKind::kParts, at);
  ++samples_;
}

void RecordingWriter::Close() {
  std::lock_guard lock(mutex_);
  CloseLocked();
}

void RecordingWriter::CloseLocked() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    if (!failed_) {
      recording::Record record;
      recording::Index* index = record.mutable_index();
      index->set_sample_count(samples_);
      for (const auto& [frame_id, offsets] : index_.Collect()) {  // increasing frame id
        recording::FrameIndex* entry = index->add_frames();
        entry->set_frame_id(frame_id);
        for (std::uint64_t o : offsets.detections) entry->add_detection_offsets(o);
        for (std::uint64_t o : offsets.skeletons) entry->add_skeleton_offsets(o);
        for (std::uint64_t o : offsets.parts) entry->add_part_offsets(o);
      }
      buffer_.clear();
      AppendDelimited(record, &buffer_);
      // The footer goes in the same write as the index, so the file either ends with both
      // or reads as an unclosed recording.
      const std::uint64_t index_offset = offset_;
      for (int i = 0; i < 8; ++i) buffer_.push_back(static_cast<char>((index_offset >> (8 * i)) & 0xff));
      buffer_.append(kRecordingFooterMagic);
      const bool sync = options_.sync_every_record;
      options_.sync_every_record = false;  // one fsync below covers the index and the metadata
      WriteBytes(buffer_);
      options_.sync_every_record = sync;
      if (sync && ::fsync(fd) != 0) throw IoError(path_ + ": fsync at close failed: " + Errno());
    }
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    index_.Discard();
    throw;
  }
  fd_ = -1;
  index_.Discard();
  if (::close(fd) != 0) throw IoError(path_ + ": close failed: " + Errno());
}

bool RecordingWriter::is_open() const {
  std::lock_guard lock(mutex_);
  return fd_ >= 0;
}

std::uint64_t RecordingWriter::bytes_written() const {
  std::lock_guard lock(mutex_);
  return offset_;
}

std::uint64_t RecordingWriter::sample_count() const {
  std::lock_guard lock(mutex_);
  return samples_;
}

}  // namespace tcap
