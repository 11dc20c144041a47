#pragma once
/// @file What an edge node's hand and face bootstrapping looks at, frame by frame: the
/// part backends (the networks) ready for one frame of this camera. Real cameras give
/// backends over the frame's image; the synthetic world gives backends over its parts
/// (synthetic/total_rig_args.h). The node knows nothing else about the source.

#include <optional>

#include "edge/bootstrap/part_backends.h"

namespace tcap {

/// A per-frame provider of part backends for one camera.
class PartSource {
 public:
  virtual ~PartSource() = default;
  /// The backends to run on frame `frame` of this camera and the frame they look at
  /// (ViewFrame::image may stay null for backends without pixels), or nothing when the
  /// source has no data for that frame. What they borrow stays valid until the next call.
  /// Called from the node's thread only.
  virtual std::optional<PartBackends> Prepare(int frame, ViewFrame* view) = 0;
};

}  // namespace tcap
