#pragma once
/// @file The edge node: one camera's body detections published over DDS at the camera's
/// frame rate, with calibration and health, and optionally the hand and face observations
/// bootstrapped from the skeletons fusion sends back (edge_parts.h). The detections come
/// frame by frame from a DetectionSource (edge/camera: a camera's frames through a body
/// backend, or recorded / synthetic detections); the part source is an interface (part_source.h).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/body_model/body_model.h"
#include "common/dds/convert.h"
#include "common/dds/participant.h"
#include "common/geometry/camera.h"
#include "common/skeleton/detections.h"
#include "edge/camera/detection_source.h"
#include "edge/bootstrap/bootstrap_options.h"
#include "edge/node/edge_parts.h"
#include "edge/node/edge_pipeline.h"
#include "edge/node/part_source.h"

namespace tcap {

/// Applies a received visibility mask to outgoing detections (sets every candidate's tau
/// and the view's tau_person_ids). The edge libraries know no occupancy maps (they are
/// fusion/feedback's): the caller supplies this, e.g. OccupancyFromMask + AttachOccupancy
/// (orchestration/nodes/node_commands.cc). Called on the edge's thread, once per published frame
/// that has a fresh enough mask; it may cache the rebuilt map by the mask's frame id.
using MaskApplier = std::function<void(const dds::MaskMessage& mask, ViewDetections* view)>;

/// Options of EdgeNode.
struct EdgeNodeOptions {
  int camera_index = 0;       ///< index of the camera in the rig (the DDS key)
  std::string node_id;        ///< defaults to "edge-<camera name>"
  double fps = 25.0;          ///< publishing rate (Hz) of the source
  int first_frame = 0;        ///< first source frame to publish
  int last_frame = -1;        ///< inclusive; -1 = the source's last frame (a live source: until stopped)
  /// Wall-clock time (ns since the epoch, dds::WallClockNs) of frame first_frame's capture;
  /// edges replaying one rig get the same value so their frames line up as a synchronised
  /// rig's would. 0: as soon as the fusion node is found. A start already past (an edge
  /// restarted mid-run, or one that took long to load) skips to the next frame due on that
  /// schedule; the frames skipped are counted (EdgeRunSummary::frames_late_start).
  ///
  /// Overload policy (not paced): frame f is due at start + (f - first_frame) / fps, as a
  /// live camera's would be. An edge that falls behind publishes its frames late while the
  /// lag stays within max_lag_ms (a camera's few buffered frames); past it (frame f + 1 has
  /// been due for max_lag_ms when frame f comes to be read) it skips to the newest due
  /// frame. Every frame skipped is counted (EdgeRunSummary::frames_behind), in the summary,
  /// the health report (frames_lost and counters) and so in the metrics. A run stopped while
  /// behind counts the due frames it did not reach too.
  int64_t start_wall_ns = 0;
  /// Not paced: the lag behind the frame clock an edge may build up before it sheds frames
  /// (ms, >= 0; 0: always the newest due frame).
  double max_lag_ms = 500;
  /// How long to wait for the fusion node's reader before publishing anyway (s).
  double wait_for_fusion_s = 10.0;
  /// How long to wait at the end for the fusion node to acknowledge everything (s).
  double linger_s = 5.0;
  dds::ParticipantOptions dds;
  /// Hand and face bootstrapping (see PartMode); anything but kOff needs a PartSource.
  PartMode parts = PartMode::kOff;
  /// kSynchronous: how long after publishing frame t's detections the edge waits for
  /// fusion's skeletons of frame t (ms). Past it the frame's parts are skipped and counted
  /// as late; the next frame's detections are never held back longer than this.
  double skeleton_deadline_ms = 40.0;
  /// Reach of the edge's local association of skeleton joints to its detections (px).
  double association_max_pixels = 25.0;
  BootstrapOptions bootstrap;
  /// Feedback: set, the latest mask fusion sent for this camera is applied to every frame
  /// published while it is fresh (see mask_max_age). Empty: masks are only counted.
  MaskApplier apply_mask;
  /// A mask of frame m is applied to frame f when f - mask_max_age <= m < f; otherwise
  /// (none yet, or fusion late or gone) frame f goes out without priors, never waiting.
  int mask_max_age = 5;
  /// The model whose hands place the regressions (PartBootstrapper); null: BuiltinBodyModel().
  /// Must outlive the node.
  const BodyModel* hand_model = nullptr;
  /// Recorded sources (video files, image folders) under flow control, with a fusion node
  /// run `recorded`: frames go out as fast as they are detected (stamped with the time they
  /// were read), but frame t only once fusion acknowledged frame t - 1 by publishing its
  /// skeletons (and, with apply_mask, the mask of frame t - 1 for this camera arrived).
  /// kSynchronous waits for frame t's skeletons without skeleton_deadline_ms. Every frame
  /// gets a part sample (empty when it has no people) so that fusion knows its parts are
  /// complete. An edge that receives skeletons of a frame it has not sent yet (restarted
  /// mid-run) skips to the frame after them.
  bool paced = false;
  /// paced: the longest wait for fusion's acknowledgement; past it the frame goes out
  /// anyway, counted in EdgeRunSummary::ack_timeouts (s).
  double ack_timeout_s = 60.0;
  /// @throws std::invalid_argument naming the offending field.
  void Validate() const;
};

/// What an edge run did.
struct EdgeRunSummary {
  int64_t published = 0;       ///< detection samples written
  /// Frames the detection source had nothing for (DetectionSource::skips: undecodable or
  /// wrong-size images); nothing is published for them and the run goes on.
  int64_t frames_failed = 0, frames_wrong_size = 0;
  /// Per frame with detections: DetectionSource::Detect (read, decode, network), ms.
  double detect_p50_ms = 0, detect_max_ms = 0;
  int64_t dropped = 0;         ///< samples the transport refused (reliable writer full)
  int64_t skeletons_received = 0;
  int64_t masks_received = 0;  ///< visibility masks for this camera
  /// Of those, refused by FromWire, by apply_mask, or for a frame id beyond the source's last
  /// frame or far ahead of this edge's (not applied).
  int64_t malformed_masks = 0;
  int64_t frames_with_mask = 0;     ///< apply_mask set: frames published with a mask's priors
  int64_t frames_without_mask = 0;  ///< apply_mask set: frames published without (no fresh mask)
  double publish_p50_ms = 0, publish_max_ms = 0;  ///< ToWire + write per sample
  /// Skeleton samples that failed FromWire or claim a frame beyond the source's last.
  int64_t malformed_skeletons = 0;
  int64_t parts_published = 0;      ///< part observations written (sum over samples)
  int64_t part_samples = 0;         ///< part observation samples written (one per bootstrapped frame)
  int64_t frames_bootstrapped = 0;  ///< frames whose people were known and bootstrapped
  /// Frames without the skeletons they needed: kSynchronous, frame t's skeletons missed
  /// the deadline; kPipelined, frame t - 1's were not there when frame t went out (the
  /// first frame included). Nothing is published for them.
  int64_t late_skeletons = 0;
  /// Per bootstrapped frame: local association + bootstrapping + ToWire + write.
  double bootstrap_p50_ms = 0, bootstrap_max_ms = 0;
  /// kSynchronous, per frame: from the detections' publication to the skeletons (or the deadline).
  double skeleton_wait_p50_ms = 0, skeleton_wait_max_ms = 0;
  /// paced: frames whose acknowledgement did not come within ack_timeout_s, and frames
  /// skipped because fusion had already gone past them (a restarted edge).
  int64_t ack_timeouts = 0, frames_skipped = 0;
  /// paced, per frame: time spent waiting for fusion's acknowledgement (ms).
  double ack_wait_p50_ms = 0, ack_wait_max_ms = 0;
  /// Where the frames went (see the overload policy of EdgeNodeOptions::start_wall_ns):
  /// frames_offered, from first_frame up to the last frame read or due before the end, is
  /// published + frames_lost; frames_lost is the sum of frames_behind, frames_late_start,
  /// frames_skipped, dropped (refused by the transport) and (not paced: nothing is published for them)
  /// frames_failed + frames_wrong_size.
  int64_t frames_offered = 0, frames_lost = 0;
  int64_t frames_behind = 0;      ///< not paced: skipped because the newest due frame was later
  int64_t frames_late_start = 0;  ///< not paced: already due when the edge started (start_wall_ns)
};

/// Publishes one camera's detections frame by frame at `fps` (capture time = start +
/// frame / fps), or as fast as fusion takes them (paced), its calibration once (transient-local, for late joiners), and a health
/// report every second; takes the skeletons and this camera's visibility masks that the
/// fusion node sends back. With options.parts set it also bootstraps every frame's hands
/// and faces (PartMode) and publishes them on the part observations topic, with the
/// detections' header (same frame id and capture time). Stops at the end of the source or
/// when `stop` becomes true.
class EdgeNode {
 public:
  /// `detections` gives each frame's detections; `parts` is the part source (null unless
  /// options.parts is set; no default, so that `EdgeNode(options, camera, {})` stays the
  /// recorded overload's).
  /// @throws std::invalid_argument on invalid options, a null detection source, or a part
  /// mode without a part source.
  EdgeNode(EdgeNodeOptions options, Camera camera, std::unique_ptr<DetectionSource> detections,
           std::unique_ptr<PartSource> parts);
  /// Detections computed beforehand, in BODY25 (RecordedDetections).
  EdgeNode(EdgeNodeOptions options, Camera camera, std::vector<ViewDetections> frames,
           std::unique_ptr<PartSource> parts = nullptr);
  EdgeRunSummary Run(const std::atomic<bool>& stop);

 private:
  EdgeNodeOptions options_;
  EdgePipeline pipeline_;
};

}  // namespace tcap
