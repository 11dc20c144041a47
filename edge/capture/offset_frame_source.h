#pragma once
/// @file A camera's frames shifted in time: rig frame f is the source's frame f + offset.
/// Cameras that were not started together are synchronised this way (the cluster config's
/// per-camera `offset:`, `tcap process --offsets`).

#include <memory>

#include "edge/capture/frame_source.h"

namespace tcap {

/// Frame `index` of this source is frame `index + offset` of the wrapped one.
class OffsetFrameSource : public FrameSource {
 public:
  /// @throws std::invalid_argument for a null source or a negative offset.
  OffsetFrameSource(std::unique_ptr<FrameSource> source, int offset);

  FrameRead Read(int index) override;
  /// The wrapped count less the offset (never negative).
  std::optional<int> FrameCount() const override;
  cv::Size ImageSize() const override { return source_->ImageSize(); }
  const std::string& Name() const override { return name_; }

 private:
  std::unique_ptr<FrameSource> source_;
  int offset_;
  std::string name_;
};

}  // namespace tcap
