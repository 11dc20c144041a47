#include "edge/capture/offset_frame_source.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tcap {

OffsetFrameSource::OffsetFrameSource(std::unique_ptr<FrameSource> source, int offset)
    : source_(std::move(source)), offset_(offset) {
  if (!source_) throw std::invalid_argument("OffsetFrameSource: no source");
  if (offset < 0) throw std::invalid_argument("OffsetFrameSource: offset must be >= 0, not " + std::to_string(offset));
  name_ = source_->Name() + (offset_ > 0 ? " from frame " + std::to_string(offset_) : "");
}

FrameRead OffsetFrameSource::Read(int index) { return source_->Read(index + offset_); }

std::optional<int> OffsetFrameSource::FrameCount() const {
  const std::optional<int> count = source_->FrameCount();
  if (!count) return std::nullopt;
  return std::max(0, *count - offset_);
}

}  // namespace tcap
