#pragma once
/// @file The edge node: one camera's body detections published over DDS at the camera's
/// frame rate, with calibration and health. The frame source is recorded detections for now.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "common/dds/participant.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"

namespace tcap {

/// Options of EdgeNode.
struct EdgeNodeOptions {
  int camera_index = 0;       ///< index of the camera in the rig (the DDS key)
  std::string node_id;        ///< defaults to "edge-<camera name>"
  double fps = 25.0;          ///< publishing rate (Hz) of the source
  int first_frame = 0;        ///< first source frame to publish
  int last_frame = -1;        ///< inclusive; -1 = the source's last frame
  /// Wall-clock time (ns since the epoch, dds::WallClockNs) of frame first_frame's capture;
  /// edges replaying one rig get the same value so their frames line up as a synchronised
  /// rig's would. 0: as soon as the fusion node is found. A start already past (an edge
  /// restarted mid-run) skips to the next frame due on that schedule.
  int64_t start_wall_ns = 0;
  /// How long to wait for the fusion node's reader before publishing anyway (s).
  double wait_for_fusion_s = 10.0;
  /// How long to wait at the end for the fusion node to acknowledge everything (s).
  double linger_s = 5.0;
  dds::ParticipantOptions dds;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// What an edge run did.
struct EdgeRunSummary {
  int64_t published = 0;       ///< detection samples written
  int64_t dropped = 0;         ///< samples the transport refused (reliable writer full)
  int64_t skeletons_received = 0;
  int64_t masks_received = 0;  ///< visibility masks for this camera
  double publish_p50_ms = 0, publish_max_ms = 0;  ///< ToWire + write per sample
};

/// Publishes one camera's detections frame by frame at `fps` (capture time = start +
/// frame / fps), its calibration once (transient-local, for late joiners), and a health
/// report every second; takes the skeletons and this camera's visibility masks that the
/// fusion node sends back. Stops at the end of the source or when `stop` becomes true.
class EdgeNode {
 public:
  /// @throws std::invalid_argument on invalid options or a camera index outside the rig.
  EdgeNode(EdgeNodeOptions options, Camera camera, std::vector<ViewDetections> frames);
  EdgeRunSummary Run(const std::atomic<bool>& stop);

 private:
  EdgeNodeOptions options_;
  Camera camera_;
  std::vector<ViewDetections> frames_;
};

}  // namespace tcap
