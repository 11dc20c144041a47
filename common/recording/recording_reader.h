#pragma once
/// @file Reads a recording file (layout in idl/proto/recording.proto), closed or not.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"

namespace tcap {

class RecordFile;

/// What a sample record holds.
enum class RecordedSampleKind { kBodyDetections, kSkeletons, kPartObservations };

/// Where and when one sample was recorded (no payload).
struct RecordedSampleInfo {
  /// Detections, skeletons or part observations.
  RecordedSampleKind kind = RecordedSampleKind::kBodyDetections;
  /// Frame the sample belongs to.
  std::int64_t frame_id = 0;
  /// Camera of a body-detections or part-observations sample; -1 for skeletons.
  int camera_index = -1;
  /// When the frame was captured, ns since the Unix epoch.
  std::int64_t capture_time_ns = 0;
  /// When the sample was sent (detections, parts) or published (skeletons), ns since the epoch.
  std::int64_t send_time_ns = 0;
  /// Byte offset of the record (its length prefix) in the file, and its size with prefix.
  std::uint64_t byte_offset = 0, byte_size = 0;
};

/// One recorded Skeletons sample: the 3D people fusion published for a frame.
struct RecordedSkeletons {
  std::int64_t frame_id = 0;         ///< frame the people were estimated for
  std::int64_t capture_time_ns = 0;  ///< ns since the Unix epoch
  std::int64_t publish_time_ns = 0;  ///< ns since the Unix epoch
  std::vector<Skeleton3D> people;
};

/// One recorded PartObservations sample: the hands and faces one camera's edge reported
/// for a frame.
struct RecordedPartObservations {
  int camera_index = -1;             ///< the view; every part's `view` equals it
  std::int64_t frame_id = 0;         ///< frame the parts were observed in
  std::int64_t capture_time_ns = 0;  ///< ns since the Unix epoch
  std::int64_t send_time_ns = 0;     ///< ns since the Unix epoch
  std::vector<PartObservation> parts;  ///< in the order the edge sent them
};

/// The part observations of one frame: entry c holds camera c's parts (empty when that
/// camera sent none or no sample).
using FrameParts = std::vector<std::vector<PartObservation>>;

/// Reads a recording. The constructor checks the magic, reads the header (rig, layout) and
/// the index: from the footer when the file was closed, otherwise by scanning the records
/// from the start up to the first incomplete one. Sample payloads are read on demand by the
/// accessors, which open the file again, so a reader may be used from several threads.
///
/// A file cut at any byte (crash, power cut, copy in progress) never throws: the reader
/// keeps every whole record before the cut and explains the loss in warnings(). Damage
/// that a cut cannot explain throws IoError naming the file and the byte offset.
class RecordingReader {
 public:
  /// Opens and indexes `path`.
  /// @throws IoError "<path>: ..." when the file cannot be read, does not start with
  /// "TCAPREC1", has a header of a newer format version or an invalid header, or holds a
  /// record (in a file read by scanning) that is corrupt: a byte count that is no varint or
  /// exceeds kMaxRecordBytes, bytes that do not parse, an unknown record type, a second
  /// header, or data after the index that is not its footer.
  explicit RecordingReader(const std::string& path);

  /// The file this reader reads.
  const std::string& path() const { return path_; }
  /// False only when the file was cut before its header was whole: then there are no
  /// cameras, no layout and no samples, and warnings() says so.
  bool has_header() const { return has_header_; }
  /// True when the index came from the footer; false when the file was scanned.
  bool used_index() const { return used_index_; }
  /// Human-readable notes on what could not be read (truncation, a damaged footer); empty
  /// for an intact, properly closed file.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The rig, in view order (sample camera indices refer to it).
  const std::vector<Camera>& cameras() const { return cameras_; }
  /// The skeleton layout of every detection sample.
  const SkeletonLayout& layout() const { return layout_; }
  /// Header.format_version (at most kRecordingFormatVersion, or the reader would have thrown).
  std::uint32_t format_version() const { return format_version_; }
  /// Version of the tcap build that wrote the file.
  const std::string& tcap_version() const { return tcap_version_; }
  /// When the writer opened the file, ns since the Unix epoch.
  std::int64_t creation_time_ns() const { return creation_time_ns_; }

  /// Number of whole sample records (detections, skeletons and part observations).
  std::size_t sample_count() const { return entries_.size(); }
  /// Frame ids with at least one body-detections sample, increasing; entry i is the frame
  /// id of DetectionsByFrame()[i].
  std::vector<std::int64_t> DetectionFrameIds() const;

  /// Every sample's kind, frame, camera, times and place in the file, in arrival order.
  /// @throws IoError naming the byte offset of a record that is corrupt.
  std::vector<RecordedSampleInfo> Samples() const;
  /// The body detections of every frame that has some, in increasing frame id; views in
  /// camera order. A camera without a sample for a frame gets empty ViewDetections shaped
  /// for layout(); of two samples for the same camera and frame the first one is kept.
  /// @throws IoError naming the byte offset of a corrupt record or of a sample whose
  /// camera, layout or shape does not match the header.
  std::vector<FrameDetections> DetectionsByFrame() const;
  /// The body detections of one frame (all views; empty ones where a camera has none),
  /// reading only that frame's records. @throws IoError as DetectionsByFrame().
  FrameDetections DetectionsOfFrame(std::int64_t frame_id) const;
  /// Every Skeletons sample, in arrival order. @throws IoError as DetectionsByFrame().
  std::vector<RecordedSkeletons> Skeletons() const;

  /// Frame ids with at least one part-observations sample, increasing; entry i is the
  /// frame id of PartsByFrame()[i]. Empty for recordings without parts (older files too).
  std::vector<std::int64_t> PartFrameIds() const;
  /// The part observations of every frame that has some, in increasing frame id; views in
  /// camera order. Of two samples for the same camera and frame the first one is kept.
  /// @throws IoError naming the byte offset of a corrupt record or of a sample whose
  /// camera does not match the header or whose parts are misshapen (kind, keypoint count,
  /// pose or orientation length; see PartObservationFromProto).
  std::vector<FrameParts> PartsByFrame() const;
  /// The part observations of one frame (all views; empty where a camera has none),
  /// reading only that frame's records. @throws IoError as PartsByFrame().
  FrameParts PartsOfFrame(std::int64_t frame_id) const;
  /// Every PartObservations sample, repeats included, in arrival order.
  /// @throws IoError as PartsByFrame().
  std::vector<RecordedPartObservations> PartObservations() const;

 private:
  /// One whole sample record, from the index or the scan.
  struct Entry {
    std::uint64_t offset = 0, end = 0;
    RecordedSampleKind kind = RecordedSampleKind::kBodyDetections;
    std::int64_t frame_id = 0;
  };
  bool LoadIndex(RecordFile& file, std::uint64_t header_end);
  void Scan(RecordFile& file, std::uint64_t header_end);
  void ReadDetections(RecordFile& file, const Entry& entry, FrameDetections* frame, std::vector<bool>* filled) const;
  /// Reads and checks one part-observations record (camera against the header, parts'
  /// shapes). @throws IoError naming the record's byte offset.
  RecordedPartObservations ReadParts(RecordFile& file, const Entry& entry) const;
  /// The rig camera a sample names, checked against the header (index in the rig, same
  /// name). @throws IoError prefixed with `where` otherwise.
  const Camera& SampleCamera(const std::string& where, uint32_t camera_index, const std::string& camera_name) const;
  /// Fills `frame` (one entry per camera) from one frame's part-observation entries, the
  /// first sample of a camera standing. @throws IoError as ReadParts.
  void ReadFrameParts(RecordFile& file, const std::vector<std::size_t>& entries, FrameParts* frame) const;
  FrameDetections EmptyFrame() const;

  std::string path_;
  bool has_header_ = false;
  bool used_index_ = false;
  std::vector<std::string> warnings_;
  std::vector<Camera> cameras_;
  SkeletonLayout layout_;
  std::uint32_t format_version_ = 0;
  std::string tcap_version_;
  std::int64_t creation_time_ns_ = 0;
  std::vector<Entry> entries_;                                      // increasing offset = arrival order
  std::map<std::int64_t, std::vector<std::size_t>> frame_entries_;  // frame id -> detection entries
  std::map<std::int64_t, std::vector<std::size_t>> part_entries_;   // frame id -> part-observation entries
};

/// A recording as the offline pipeline consumes it (cf. orchestration's RecordedSequence).
struct RecordingSequence {
  /// The rig, in view order.
  std::vector<Camera> cameras;
  /// The layout of every view's detections.
  SkeletonLayout layout;
  /// frame_ids[i] is the frame id of frames[i] (increasing; gaps where no camera sent).
  std::vector<std::int64_t> frame_ids;
  /// Per frame, the views in camera order (see RecordingReader::DetectionsByFrame()).
  std::vector<FrameDetections> frames;
  /// RecordingReader::warnings(), for the caller to show.
  std::vector<std::string> warnings;
};

/// Reads the rig and every frame of detections of a recording (see RecordingReader).
/// @throws IoError as RecordingReader, and when the file was cut before its header was
/// whole (nothing to replay).
RecordingSequence ReadRecordingSequence(const std::string& path);

}  // namespace tcap
