#pragma once
/// @file A camera's frames from still images: every image of a folder in name order, or the
/// files a printf pattern such as frames/%06d.jpg numbers.

#include <string>
#include <vector>

#include "edge/capture/frame_source.h"

namespace tcap {

/// Frames of an image sequence by index. A folder gives its images (.jpg, .jpeg, .png,
/// .bmp, .tif, .tiff, .webp, .ppm, .pgm; case ignored; other files skipped) sorted by file
/// name, so names must sort in frame order (zero-padded numbers). A pattern with one integer
/// conversion (%d, %06d, ...) numbers frame i as file first + i, where first is 0, or 1
/// when there is no file 0; the sequence ends at the first missing number. A file that
/// does not decode is kFailed; the frames after it are still read.
class ImageSequenceSource : public FrameSource {
 public:
  /// @throws std::invalid_argument for a pattern that is not one integer conversion;
  /// std::runtime_error naming the folder or pattern when it is missing, holds no image,
  /// or its first image does not decode.
  explicit ImageSequenceSource(std::string folder_or_pattern);

  FrameRead Read(int index) override;
  std::optional<int> FrameCount() const override { return static_cast<int>(files_.size()); }
  cv::Size ImageSize() const override { return size_; }
  const std::string& Name() const override { return name_; }

  /// The file of frame `index` (index < FrameCount()).
  const std::string& File(int index) const { return files_.at(index); }

 private:
  void ListFolder(const std::string& folder);
  void ExpandPattern(const std::string& pattern);

  std::string name_;
  std::vector<std::string> files_;
  cv::Size size_;
};

}  // namespace tcap
