#pragma once
/// @file Writes a recording file (layout in idl/proto/recording.proto): the rig and layout
/// first, then every sample as it arrives, then an index and footer at close.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/recording/index_spill.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

/// How hard RecordingWriter pushes each record towards the disk.
struct RecordingWriterOptions {
  /// true (default): fdatasync after every record, so a power cut loses at most the record
  /// being written. false: every record is still handed to the OS at once (a crash of the
  /// process loses nothing), but the kernel decides when it reaches the disk; for
  /// scratch files and tests, where one disk flush per record is wasted time.
  bool sync_every_record = true;
};

/// Writes one recording. Open() writes the magic and the header; each Append() writes one
/// sample record and hands it to the OS (and the disk, see RecordingWriterOptions) before
/// returning; Close() appends the index and the footer that let readers seek. A file that
/// is never closed (crash, power cut) stays readable up to its last whole record.
///
/// All member functions may be called from several threads; records are written in call
/// order, which is the "arrival order" readers report.
class RecordingWriter {
 public:
  /// A writer with no file; call Open().
  RecordingWriter() = default;
  /// Opens `path` like Open().
  RecordingWriter(const std::string& path, const std::vector<Camera>& cameras, const SkeletonLayout& layout,
                  RecordingWriterOptions options = {});
  /// Closes the file like Close() but swallows its errors (a destructor must not throw);
  /// call Close() yourself to learn whether the index reached the disk.
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Creates (or truncates) `path`, creating missing parent folders, and writes the magic
  /// and the header: format version, tcap version, `layout` in full, `cameras` in view
  /// order (sample camera indices refer to it) and the creation time.
  /// @throws std::logic_error when a file is already open; std::invalid_argument when
  /// `cameras` is empty or the layout is invalid; IoError naming the file when it cannot
  /// be created or written.
  void Open(const std::string& path, const std::vector<Camera>& cameras, const SkeletonLayout& layout,
            RecordingWriterOptions options = {});

  /// Appends the body detections of camera `camera_index` for frame `frame_id`, captured
  /// at `capture_time_ns` and sent by the edge at `send_time_ns` (ns since the Unix epoch).
  /// @throws std::invalid_argument (nothing written) for a camera index outside the rig, a
  /// frame id outside 0..kMaxFrameId, or detections not shaped for the layout
  /// (DetectionsShapeError); std::logic_error
  /// when no file is open; IoError when the write fails (the writer then refuses further
  /// appends: the file ends with at most one partial record, which readers skip).
  void Append(int camera_index, std::int64_t frame_id, std::int64_t capture_time_ns, std::int64_t send_time_ns,
              const ViewDetections& detections);

  /// Appends the 3D skeletons fusion published for frame `frame_id` (made from images
  /// captured at `capture_time_ns`, published at `publish_time_ns`, ns since the epoch).
  /// @throws std::invalid_argument (nothing written) for a frame id outside
  /// 0..kMaxFrameId; std::logic_error when no file is open; IoError when the write
  /// fails.
  void Append(std::int64_t frame_id, std::int64_t capture_time_ns, std::int64_t publish_time_ns,
              const std::vector<Skeleton3D>& people);

  /// Appends the hand and face observations of camera `camera_index` for frame `frame_id`
  /// (captured at `capture_time_ns`, sent by the edge at `send_time_ns`, ns since the Unix
  /// epoch); an empty `parts` is still a sample (the edge saw no hand or face). Values are
  /// stored bit for bit; every part's `view` must be `camera_index`.
  /// @throws std::invalid_argument (nothing written) for a camera index outside the rig, a
  /// frame id outside 0..kMaxFrameId, or a part, named by its index, of another view or with a PartShapeError
  /// (recording_format.h); std::logic_error when no file is open; IoError when the write
  /// fails (as for the detections Append).
  void AppendPartObservations(int camera_index, std::int64_t frame_id, std::int64_t capture_time_ns,
                              std::int64_t send_time_ns, const std::vector<PartObservation>& parts);

  /// Writes the index and the footer, syncs and closes the file. Does nothing when no file
  /// is open. After a failed write only the file descriptor is closed (no index: readers
  /// scan the file instead).
  /// @throws IoError naming the file when the index, footer or close fails.
  void Close();

  /// Whether a file is open.
  bool is_open() const;
  /// Bytes written to the current (or last) file so far.
  std::uint64_t bytes_written() const;
  /// Sample records written to the current (or last) file so far.
  std::uint64_t sample_count() const;

 private:
  void WriteBytes(const std::string& bytes);
  void RequireOpen(const char* what) const;
  void RequireCamera(int camera_index) const;
  void RequireFrameId(std::int64_t frame_id) const;
  void CloseLocked();

  mutable std::mutex mutex_;
  std::string path_;
  int fd_ = -1;
  bool failed_ = false;
  RecordingWriterOptions options_;
  std::vector<Camera> cameras_;
  SkeletonLayout layout_;
  std::uint64_t offset_ = 0;
  std::uint64_t samples_ = 0;
  IndexSpill index_;  ///< on disk until Close(): memory stays flat however long the run
  std::string buffer_;  // reused serialisation buffer: one allocation for the whole file
};

}  // namespace tcap
