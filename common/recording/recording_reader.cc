#include "common/recording/recording_reader.h"

#include <algorithm>
#include <optional>

#include "common/io/io_error.h"
#include "common/recording/record_file.h"
#include "common/recording/recording_format.h"
#include "idl/proto/recording.pb.h"

namespace tcap {
namespace {

std::string Printable(const std::string& bytes) {
  std::string out;
  for (unsigned char c : bytes) {
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return "\"" + out + "\"";
}

std::string At(std::uint64_t offset) { return "record at byte " + std::to_string(offset); }

std::string KindName(const recording::Record& record) {
  switch (record.body_case()) {
    case recording::Record::kHeader:
      return "header";
    case recording::Record::kBodyDetections:
      return "body-detections sample";
    case recording::Record::kSkeletons:
      return "skeletons sample";
    case recording::Record::kPartObservations:
      return "part-observations sample";
    case recording::Record::kIndex:
      return "index";
    default:
      return "record of no known type";
  }
}

// Why a sample record's frame id cannot be one (outside 0..kMaxFrameId), or nothing.
std::optional<std::string> FrameIdError(const recording::Record& record) {
  std::int64_t id = 0;
  switch (record.body_case()) {
    case recording::Record::kBodyDetections: id = record.body_detections().frame_id(); break;
    case recording::Record::kSkeletons: id = record.skeletons().frame_id(); break;
    case recording::Record::kPartObservations: id = record.part_observations().frame_id(); break;
    default: return std::nullopt;
  }
  if (id >= 0 && id <= kMaxFrameId) return std::nullopt;
  return "frame id " + std::to_string(id) + " is outside 0.." + std::to_string(kMaxFrameId);
}

std::string WholeSamples(std::size_t n) { return std::to_string(n) + (n == 1 ? " whole sample" : " whole samples"); }

}  // namespace

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  RecordFile file(path);
  const std::uint64_t size = file.size();
  std::string magic(kRecordingMagic.size(), '\0');
  magic.resize(file.ReadAt(0, magic.size(), magic.data()));
  if (magic.size() < kRecordingMagic.size() && kRecordingMagic.substr(0, magic.size()) == magic) {
    warnings_.push_back(path + ": truncated at byte " + std::to_string(size) +
                        " inside the magic: the file holds no header, so no cameras and no samples");
    return;
  }
  if (magic != kRecordingMagic) {
    if (magic.rfind("TCAPREC", 0) == 0) {
      throw IoError(path + ": file layout " + Printable(magic) +
                    " is not the \"TCAPREC1\" this tcap reads; a newer tcap wrote it");
    }
    throw IoError(path + ": not a tcap recording: it starts with " + Printable(magic) +
                  ", expected the magic \"TCAPREC1\"");
  }

  recording::Record record;
  std::string why;
  std::uint64_t header_end = 0;
  const std::uint64_t header_at = kRecordingMagic.size();
  switch (file.Read(header_at, &record, &why, &header_end)) {
    case Framing::kEnd:
    case Framing::kTruncated:
      warnings_.push_back(path + ": truncated at byte " + std::to_string(size) +
                          " inside the header (which starts at byte 8): the file holds no cameras and no samples");
      return;
    case Framing::kCorrupt:
      throw IoError(path + ": header " + At(header_at) + ": " + why);
    case Framing::kWhole:
      break;
  }
  if (!record.has_header())
    throw IoError(path + ": the " + At(header_at) + " is a " + KindName(record) + ", expected the header");
  const recording::Header& header = record.header();
  if (header.format_version() == 0) throw IoError(path + ": header: format_version is missing (0)");
  if (header.format_version() > kRecordingFormatVersion) {
    throw IoError(path + ": header: format version " + std::to_string(header.format_version()) + " (written by tcap " +
                  header.tcap_version() + ") is newer than this reader, which reads versions up to " +
                  std::to_string(kRecordingFormatVersion) + "; read it with a newer tcap");
  }
  layout_ = LayoutFromProto(header.layout(), path + ": header");
  if (header.layout_name() != layout_.name) {
    throw IoError(path + ": header: layout_name '" + header.layout_name() + "' differs from the stored layout '" +
                  layout_.name + "'");
  }
  for (const recording::Camera& c : header.calibration().cameras())
    cameras_.push_back(CameraFromProto(c, path + ": header"));
  if (cameras_.empty()) throw IoError(path + ": header: the calibration holds no cameras");
  format_version_ = header.format_version();
  tcap_version_ = header.tcap_version();
  creation_time_ns_ = header.creation_time_ns();
  has_header_ = true;

  if (!LoadIndex(file, header_end)) Scan(file, header_end);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].kind == RecordedSampleKind::kBodyDetections) frame_entries_[entries_[i].frame_id].push_back(i);
    if (entries_[i].kind == RecordedSampleKind::kPartObservations) part_entries_[entries_[i].frame_id].push_back(i);
  }
}

bool RecordingReader::LoadIndex(RecordFile& file, std::uint64_t header_end) {
  const std::uint64_t size = file.size();
  if (size < header_end + kRecordingFooterBytes) return false;
  char footer[kRecordingFooterBytes];
  file.ReadAt(size - kRecordingFooterBytes, sizeof footer, footer);
  if (std::string_view(footer + 8, 8) != kRecordingFooterMagic) return false;
  std::uint64_t index_at = 0;
  for (int i = 7; i >= 0; --i) index_at = (index_at << 8) | static_cast<unsigned char>(footer[i]);

  auto unusable = [&](const std::string& why) {
    warnings_.push_back(path_ + ": the index is unusable (" + why + "); read the file by scanning instead");
    return false;
  };
  const std::uint64_t footer_at = size - kRecordingFooterBytes;
  if (index_at < header_end || index_at >= footer_at) {
    return unusable("the footer points to byte " + std::to_string(index_at) + ", outside the records");
  }
  recording::Record record;
  std::string why;
  std::uint64_t end = 0;
  if (file.Read(index_at, &record, &why, &end) != Framing::kWhole) return unusable(At(index_at) + ": " + why);
  if (!record.has_index()) return unusable("the " + At(index_at) + " is a " + KindName(record));
  if (end != footer_at) return unusable("it ends at byte " + std::to_string(end) + ", not at the footer");

  std::vector<Entry> entries;
  for (const recording::FrameIndex& frame : record.index().frames()) {
    if (frame.frame_id() < 0 || frame.frame_id() > kMaxFrameId) {
      return unusable("it lists frame id " + std::to_string(frame.frame_id()) + ", outside 0.." +
                      std::to_string(kMaxFrameId));
    }
    for (std::uint64_t o : frame.detection_offsets())
      entries.push_back({o, 0, RecordedSampleKind::kBodyDetections, frame.frame_id()});
    for (std::uint64_t o : frame.skeleton_offsets())
      entries.push_back({o, 0, RecordedSampleKind::kSkeletons, frame.frame_id()});
    for (std::uint64_t o : frame.part_offsets())
      entries.push_back({o, 0, RecordedSampleKind::kPartObservations, frame.frame_id()});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.offset < b.offset; });
  if (entries.size() != record.index().sample_count()) {
    return unusable("it lists " + std::to_string(entries.size()) + " samples but counts " +
                    std::to_string(record.index().sample_count()));
  }
  // Records are contiguous, so the offsets must tile the bytes between the header and the
  // index: that gives every record's end, which reads check against its byte count.
  if ((entries.empty() ? index_at : entries.front().offset) != header_end) {
    return unusable("the first sample is not right after the header at byte " + std::to_string(header_end));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    entries[i].end = i + 1 < entries.size() ? entries[i + 1].offset : index_at;
    if (entries[i].end <= entries[i].offset) return unusable("sample offsets repeat or pass the index");
  }
  entries_ = std::move(entries);
  used_index_ = true;
  return true;
}

void RecordingReader::Scan(RecordFile& file, std::uint64_t header_end) {
  const std::uint64_t size = file.size();
  recording::Record record;
  std::string why;
  for (std::uint64_t offset = header_end;;) {
    std::uint64_t end = 0;
    const Framing framing = file.Read(offset, &record, &why, &end);
    if (framing == Framing::kEnd) {
      warnings_.push_back(path_ + ": ends at byte " + std::to_string(size) +
                          " without an index: the recording was not closed; replaying the " +
                          WholeSamples(entries_.size()));
      return;
    }
    if (framing == Framing::kCorrupt) {
      const std::uint64_t data_end = file.EndOfData();
      const bool runs_into_zeros = data_end < size && data_end < std::max(end, offset + 1);
      if (!runs_into_zeros) throw IoError(path_ + ": " + At(offset) + ": " + why);
    }
    if (framing != Framing::kWhole) {
      warnings_.push_back(path_ + ": truncated at byte " + std::to_string(size) + ": the last " +
                          std::to_string(size - offset) + " bytes do not form a whole message; replaying the " +
                          WholeSamples(entries_.size()) + " before it");
      return;
    }
    if (const std::optional<std::string> bad = FrameIdError(record)) throw IoError(path_ + ": " + At(offset) + ": " + *bad);
    switch (record.body_case()) {
      case recording::Record::kBodyDetections:
        entries_.push_back({offset, end, RecordedSampleKind::kBodyDetections, record.body_detections().frame_id()});
        break;
      case recording::Record::kSkeletons:
        entries_.push_back({offset, end, RecordedSampleKind::kSkeletons, record.skeletons().frame_id()});
        break;
      case recording::Record::kPartObservations:
        entries_.push_back(
            {offset, end, RecordedSampleKind::kPartObservations, record.part_observations().frame_id()});
        break;
      case recording::Record::kIndex: {
        // Only the footer may follow the index; a cut one is the writer's last write, cut.
        std::string footer;
        for (int i = 0; i < 8; ++i) footer.push_back(static_cast<char>((offset >> (8 * i)) & 0xff));
        footer.append(kRecordingFooterMagic);
        std::string tail(static_cast<std::size_t>(std::min<std::uint64_t>(size - end, footer.size() + 1)), '\0');
        tail.resize(file.ReadAt(end, tail.size(), tail.data()));
        // A whole footer with a wrong offset was already reported by LoadIndex.
        const bool rejected_footer = tail.size() == footer.size() && tail.ends_with(kRecordingFooterMagic);
        if (!rejected_footer && (tail.size() > footer.size() || footer.compare(0, tail.size(), tail) != 0)) {
          throw IoError(path_ + ": the " + std::to_string(size - end) + " bytes after the index at byte " +
                        std::to_string(offset) + " are not its footer");
        }
        if (tail.size() < footer.size()) {
          warnings_.push_back(path_ + ": truncated at byte " + std::to_string(size) + ": the footer has " +
                              std::to_string(tail.size()) + " of its 16 bytes; the index was rebuilt by scanning, " +
                              "replaying all the " + WholeSamples(entries_.size()));
        }
        return;
      }
      default:
        throw IoError(path_ + ": " + At(offset) + ": a second header");
    }
    offset = end;
  }
}

std::vector<std::int64_t> RecordingReader::DetectionFrameIds() const {
  std::vector<std::int64_t> ids;
  ids.reserve(frame_entries_.size());
  for (const auto& [id, entries] : frame_entries_) ids.push_back(id);
  return ids;
}

namespace {

/// The frame id of a sample record of kind `kind` (0 for a record of another kind).
std::int64_t FrameIdOf(const recording::Record& record, recording::Record::BodyCase kind) {
  switch (kind) {
    case recording::Record::kBodyDetections: return record.body_detections().frame_id();
    case recording::Record::kSkeletons: return record.skeletons().frame_id();
    case recording::Record::kPartObservations: return record.part_observations().frame_id();
    default: return 0;
  }
}

/// The record type of a sample kind.
recording::Record::BodyCase BodyCaseOf(RecordedSampleKind kind) {
  switch (kind) {
    case RecordedSampleKind::kBodyDetections: return recording::Record::kBodyDetections;
    case RecordedSampleKind::kSkeletons: return recording::Record::kSkeletons;
    case RecordedSampleKind::kPartObservations: return recording::Record::kPartObservations;
  }
  return recording::Record::BODY_NOT_SET;
}

/// Reads the whole record of `offset`..`end` that the index or the scan promised, of the
/// expected kind and frame. @throws IoError naming the byte offset otherwise.
void ReadPromised(RecordFile& file, const std::string& path, std::uint64_t offset, std::uint64_t end,
                  recording::Record::BodyCase kind, std::int64_t frame_id, recording::Record* record) {
  std::string why;
  std::uint64_t actual_end = 0;
  const Framing framing = file.Read(offset, record, &why, &actual_end);
  if (framing != Framing::kWhole) throw IoError(path + ": " + At(offset) + ": " + (why.empty() ? "missing" : why));
  if (actual_end != end) {
    throw IoError(path + ": " + At(offset) + ": its byte count ends it at byte " + std::to_string(actual_end) +
                  " but the next record starts at byte " + std::to_string(end) + " (a corrupt length or index)");
  }
  if (record->body_case() != kind || FrameIdOf(*record, kind) != frame_id) {
    throw IoError(path + ": " + At(offset) + ": the index promised another sample than this " + KindName(*record));
  }
}

}  // namespace

std::vector<RecordedSampleInfo> RecordingReader::Samples() const {
  std::vector<RecordedSampleInfo> out;
  if (entries_.empty()) return out;
  RecordFile file(path_);
  recording::Record record;
  for (const Entry& e : entries_) {
    RecordedSampleInfo info;
    info.kind = e.kind;
    info.frame_id = e.frame_id;
    info.byte_offset = e.offset;
    info.byte_size = e.end - e.offset;
    ReadPromised(file, path_, e.offset, e.end, BodyCaseOf(e.kind), e.frame_id, &record);
    switch (e.kind) {
      case RecordedSampleKind::kBodyDetections:
        info.camera_index = static_cast<int>(record.body_detections().camera_index());
        info.capture_time_ns = record.body_detections().capture_time_ns();
        info.send_time_ns = record.body_detections().send_time_ns();
        break;
      case RecordedSampleKind::kSkeletons:
        info.capture_time_ns = record.skeletons().capture_time_ns();
        info.send_time_ns = record.skeletons().publish_time_ns();
        break;
      case RecordedSampleKind::kPartObservations:
        info.camera_index = static_cast<int>(record.part_observations().camera_index());
        info.capture_time_ns = record.part_observations().capture_time_ns();
        info.send_time_ns = record.part_observations().send_time_ns();
        break;
    }
    out.push_back(info);
  }
  return out;
}

const Camera& RecordingReader::SampleCamera(const std::string& where, uint32_t camera_index,
                                            const std::string& camera_name) const {
  if (camera_index >= cameras_.size()) {
    throw IoError(where + ": camera index outside the rig of " + std::to_string(cameras_.size()) + " cameras");
  }
  const Camera& camera = cameras_[camera_index];
  if (camera_name != camera.name()) {
    throw IoError(where + ": camera name '" + camera_name + "' differs from the header's '" + camera.name() + "'");
  }
  return camera;
}

FrameDetections RecordingReader::EmptyFrame() const {
  return FrameDetections(cameras_.size(), ViewDetections::Empty(layout_.joint_count(), layout_.limb_count()));
}

void RecordingReader::ReadDetections(RecordFile& file, const Entry& e, FrameDetections* frame,
                                     std::vector<bool>* filled) const {
  recording::Record record;
  ReadPromised(file, path_, e.offset, e.end, recording::Record::kBodyDetections, e.frame_id, &record);
  const recording::BodyDetections& sample = record.body_detections();
  const std::string where = path_ + ": " + At(e.offset) + " (frame " + std::to_string(e.frame_id) + ", camera " +
                            std::to_string(sample.camera_index()) + ")";
  SampleCamera(where, sample.camera_index(), sample.camera_name());
  if (sample.layout_name() != layout_.name) {
    throw IoError(where + ": layout '" + sample.layout_name() + "' differs from the header's '" + layout_.name + "'");
  }
  ViewDetections view = ViewDetectionsFromProto(sample, layout_, where);
  if ((*filled)[sample.camera_index()]) return;  // a repeated sample: the first one stands
  (*filled)[sample.camera_index()] = true;
  (*frame)[sample.camera_index()] = std::move(view);
}

std::vector<FrameDetections> RecordingReader::DetectionsByFrame() const {
  std::vector<FrameDetections> frames;
  if (frame_entries_.empty()) return frames;
  frames.reserve(frame_entries_.size());
  RecordFile file(path_);
  for (const auto& [id, entries] : frame_entries_) {
    frames.push_back(EmptyFrame());
    std::vector<bool> filled(cameras_.size(), false);
    for (std::size_t i : entries) ReadDetections(file, entries_[i], &frames.back(), &filled);
  }
  return frames;
}

FrameDetections RecordingReader::DetectionsOfFrame(std::int64_t frame_id) const {
  FrameDetections frame = EmptyFrame();
  const auto it = frame_entries_.find(frame_id);
  if (it == frame_entries_.end()) return frame;
  RecordFile file(path_);
  std::vector<bool> filled(cameras_.size(), false);
  for (std::size_t i : it->second) ReadDetections(file, entries_[i], &frame, &filled);
  return frame;
}

std::vector<RecordedSkeletons> RecordingReader::Skeletons() const {
  std::vector<RecordedSkeletons> out;
  RecordFile file(path_);
  recording::Record record;
  for (const Entry& e : entries_) {
    if (e.kind != RecordedSampleKind::kSkeletons) continue;
    ReadPromised(file, path_, e.offset, e.end, recording::Record::kSkeletons, e.frame_id, &record);
    const recording::Skeletons& sample = record.skeletons();
    RecordedSkeletons s;
    s.frame_id = sample.frame_id();
    s.capture_time_ns = sample.capture_time_ns();
    s.publish_time_ns = sample.publish_time_ns();
    for (const recording::Person& p : sample.people()) s.people.push_back(SkeletonFromProto(p));
    out.push_back(std::move(s));
  }
  return out;
}

RecordedPartObservations RecordingReader::ReadParts(RecordFile& file, const Entry& e) const {
  recording::Record record;
  ReadPromised(file, path_, e.offset, e.end, recording::Record::kPartObservations, e.frame_id, &record);
  const recording::PartObservations& sample = record.part_observations();
  const std::string where = path_ + ": " + At(e.offset) + " (frame " + std::to_string(e.frame_id) + ", camera " +
                            std::to_string(sample.camera_index()) + ")";
  SampleCamera(where, sample.camera_index(), sample.camera_name());
  RecordedPartObservations out;
  out.camera_index = static_cast<int>(sample.camera_index());
  out.frame_id = sample.frame_id();
  out.capture_time_ns = sample.capture_time_ns();
  out.send_time_ns = sample.send_time_ns();
  out.parts.reserve(static_cast<std::size_t>(sample.parts_size()));
  for (int i = 0; i < sample.parts_size(); ++i) {
    out.parts.push_back(
        PartObservationFromProto(sample.parts(i), out.camera_index, where + ": part " + std::to_string(i)));
  }
  return out;
}

void RecordingReader::ReadFrameParts(RecordFile& file, const std::vector<std::size_t>& entries,
                                     FrameParts* frame) const {
  frame->assign(cameras_.size(), {});
  std::vector<bool> filled(cameras_.size(), false);
  for (std::size_t i : entries) {
    RecordedPartObservations sample = ReadParts(file, entries_[i]);
    const auto c = static_cast<std::size_t>(sample.camera_index);
    if (filled[c]) continue;  // a repeated sample: the first one stands
    filled[c] = true;
    (*frame)[c] = std::move(sample.parts);
  }
}

std::vector<std::int64_t> RecordingReader::PartFrameIds() const {
  std::vector<std::int64_t> ids;
  ids.reserve(part_entries_.size());
  for (const auto& [id, entries] : part_entries_) ids.push_back(id);
  return ids;
}

std::vector<FrameParts> RecordingReader::PartsByFrame() const {
  std::vector<FrameParts> frames;
  if (part_entries_.empty()) return frames;
  frames.reserve(part_entries_.size());
  RecordFile file(path_);
  for (const auto& [id, entries] : part_entries_) ReadFrameParts(file, entries, &frames.emplace_back());
  return frames;
}

FrameParts RecordingReader::PartsOfFrame(std::int64_t frame_id) const {
  FrameParts frame(cameras_.size());
  const auto it = part_entries_.find(frame_id);
  if (it == part_entries_.end()) return frame;
  RecordFile file(path_);
  ReadFrameParts(file, it->second, &frame);
  return frame;
}

std::vector<RecordedPartObservations> RecordingReader::PartObservations() const {
  std::vector<RecordedPartObservations> out;
  if (part_entries_.empty()) return out;
  RecordFile file(path_);
  for (const Entry& e : entries_) {
    if (e.kind == RecordedSampleKind::kPartObservations) out.push_back(ReadParts(file, e));
  }
  return out;
}

RecordingSequence ReadRecordingSequence(const std::string& path) {
  const RecordingReader reader(path);
  if (!reader.has_header()) {
    throw IoError(path + ": the recording was cut before its header was whole; there is nothing to replay");
  }
  RecordingSequence sequence;
  sequence.cameras = reader.cameras();
  sequence.layout = reader.layout();
  sequence.frame_ids = reader.DetectionFrameIds();
  sequence.frames = reader.DetectionsByFrame();
  sequence.warnings = reader.warnings();
  return sequence;
}

}  // namespace tcap
