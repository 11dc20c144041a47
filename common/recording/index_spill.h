#pragma once
/// @file The index of a recording while it is written, kept on disk: memory stays bounded
/// however long the run (an in-memory index grew by ~0.4 KB a frame, issue 18's "fusion's
/// RSS rose monotonically").

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tcap {

/// Where one frame's sample records start (the content of the recording's Index record).
struct FrameOffsets {
  std::vector<std::uint64_t> detections, skeletons, parts;
};

/// The kinds of sample a recording indexes.
enum class IndexedKind : std::uint8_t { kDetections = 0, kSkeletons = 1, kParts = 2 };

/// Appends (frame id, kind, offset) entries to a side file in 64 KiB blocks and reads them
/// back once, at close. The side file is the recording's path + ".index-part"; it is
/// removed by Discard() (a run that crashed leaves it: the recording is read by scanning,
/// and the side file may be deleted).
class IndexSpill {
 public:
  IndexSpill() = default;
  ~IndexSpill();
  IndexSpill(const IndexSpill&) = delete;
  IndexSpill& operator=(const IndexSpill&) = delete;

  /// Starts an empty spill for the recording at `recording_path`.
  /// @throws IoError naming the side file when it cannot be created.
  void Open(const std::string& recording_path);
  /// Adds one entry (written to disk when the block is full).
  /// @throws IoError naming the side file when a write fails.
  void Add(std::int64_t frame_id, IndexedKind kind, std::uint64_t offset);
  /// Every entry added since Open, by increasing frame id, offsets in the order added.
  /// @throws IoError naming the side file when it cannot be read back.
  std::map<std::int64_t, FrameOffsets> Collect();
  /// Closes and removes the side file (nothing when none is open).
  void Discard();
  /// The side file's path ("" before Open).
  const std::string& path() const { return path_; }

 private:
  void Flush();

  std::string path_;
  int fd_ = -1;
  std::string block_;
};

}  // namespace tcap
