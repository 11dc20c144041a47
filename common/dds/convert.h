#pragma once
/// @file Conversions between the generated wire structs (idl/dds/tcap.idl) and the tcap
/// C++ types, in one place. ToWire returns an Owned<T> whose sequences it allocated
/// (freed by Owned); FromWire copies out of a sample (which may be a loan) and checks it,
/// throwing MalformedSample for anything inconsistent, so nodes can count and skip bad
/// samples instead of crashing on them.
///
/// Precision: pixel coordinates, scores, PAF values, occupancy priors and 3D joints travel
/// as 32-bit floats (sub-millipixel / sub-micrometre at tcap's scales); calibration as
/// doubles.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/sequence.h"
#include "common/dds/topics.h"
#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"

namespace tcap::dds {

/// C++ form of tcap::SampleHeader (see the IDL for the meaning of each field).
struct Header {
  int camera_id = -1;
  uint64_t frame_id = 0;
  int64_t capture_time_ns = 0;
  int64_t send_time_ns = 0;
  std::string node_id;

  bool operator==(const Header&) const = default;
};

/// Fills a wire header.
/// @throws std::invalid_argument when node_id is longer than 63 characters.
void ToWire(const Header& header, tcap_SampleHeader* out);
/// Copies a wire header.
/// @throws MalformedSample for a frame id beyond kMaxFrameId (frames are numbered in
/// 32-bit signed ints in files and in fusion; a larger id is corrupt or forged).
Header FromWire(const tcap_SampleHeader& header);

/// One view's detections of one frame, as published by an edge.
struct DetectionsMessage {
  Header header;                 ///< header.camera_id is the view
  std::string layout = "BODY25"; ///< a layout FindLayout knows (common/skeleton/layout.h)
  /// Candidates (with their occupancy priors tau, ViewDetections::tau_person_ids) and PAF
  /// matrices, shaped for `layout`.
  ViewDetections view;
};

/// Checks that a DetectionsMessage is consistent: known layout, one candidate list per
/// joint and one PAF per limb, PAF sizes equal to the limb's candidate counts, tau shaped
/// like the candidates with one value per tau person, finite numbers.
/// @throws MalformedSample naming the first inconsistent field.
void ValidateDetections(const DetectionsMessage& message);

/// @throws MalformedSample when the message fails ValidateDetections; std::invalid_argument
/// for a node id or layout name too long for the wire.
Owned<tcap_BodyDetections> ToWire(const DetectionsMessage& message);
/// @throws MalformedSample when the sample's sizes disagree or it fails ValidateDetections.
DetectionsMessage FromWire(const tcap_BodyDetections& sample);

/// The fused 3D skeletons of one frame.
struct SkeletonsMessage {
  Header header;                  ///< camera_id -1
  std::string layout = "BODY25";  ///< joint order of every person
  std::vector<Skeleton3D> persons;
};

/// @throws std::invalid_argument for strings too long for the wire.
Owned<tcap_Skeletons> ToWire(const SkeletonsMessage& message);
/// @throws MalformedSample for persons with different joint counts, a joint count that
/// does not match a known layout, or non-finite values.
SkeletonsMessage FromWire(const tcap_Skeletons& sample);

/// One view's hand and face observations of one frame, as published by an edge
/// (implemented in convert_parts.cc).
///
/// Wire form: PixelBox (x, y, width, height) travels as Box2D (x_min, y_min, x_max, y_max);
/// keypoints as 32-bit floats; PartObservation::view is not sent (it is header.camera_id);
/// regressed_orientation travels when regressed_pose is set or it is non-zero, and an empty
/// wire orientation reads back as zero (faces, hands without a regressor).
struct PartObservationsMessage {
  Header header;                       ///< header.camera_id is the view; frame id and capture time name the frame
  std::vector<PartObservation> parts;  ///< each with view == header.camera_id
};

/// Checks that a PartObservationsMessage is consistent, naming the offending field by its
/// wire name ("part 2 keypoints", "part 0 pose", "part 1 orientation", "part 3 zeta", ...):
/// every part of the header's view, a known kind, person_id >= -1, 21 keypoints for a hand
/// and 68 for a face, pose of 45 values or empty, finite numbers everywhere, a box with
/// width and height >= 0, keypoint scores, zeta and xi in [0, 1].
/// @throws MalformedSample naming the first inconsistent field.
void ValidatePartObservations(const PartObservationsMessage& message);

/// @throws MalformedSample when the message fails ValidatePartObservations;
/// std::invalid_argument for a node id too long for the wire.
Owned<tcap_PartObservations> ToWire(const PartObservationsMessage& message);
/// Copies a received sample (which may be a loan) and checks it: a known kind and the
/// keypoint, pose (45 or 0) and orientation (3 or 0) lengths before anything is allocated,
/// then ValidatePartObservations.
/// @throws MalformedSample naming the part and field.
PartObservationsMessage FromWire(const tcap_PartObservations& sample);

/// One view's visibility mask (implemented in convert_masks.cc): the label map of the
/// people fusion fitted at frame header.frame_id, rendered into view header.camera_id at a
/// reduced resolution, with what an OccupancyMap (fusion/feedback) needs to rebuild its
/// distance fields. Plain data: the OccupancyMap conversion lives in common/dds/mask_message.h.
///
/// Wire form (VisibilityMask): scale = width / full_width as a 32-bit float, so the full
/// image size is recovered as round(width / scale) and round(height / scale) (ToWire refuses
/// a mask whose full_height does not survive that); falloff_radius = falloff_px * scale
/// (mask pixels, 32-bit float, so falloff_px reads back to float precision) and
/// falloff_power 1 (the linear fall-off OccupancyMap implements); labels run-length encoded
/// (MASK_RLE, see EncodeMaskRle). FromWire also reads MASK_RAW.
struct MaskMessage {
  Header header;                 ///< header.camera_id is the view
  int width = 0, height = 0;     ///< mask size (pixels), each in [1, 65535]
  int full_width = 0, full_height = 0;  ///< the camera's image size (pixels)
  double falloff_px = 24.0;      ///< full-resolution pixels outside a mask at which tau reaches 0
  std::vector<int> person_ids;   ///< label l > 0 is person_ids[l - 1]; at most 255 people
  std::vector<uint8_t> labels;   ///< width * height labels, row-major, 0 = background

  bool operator==(const MaskMessage&) const = default;
};

/// Run-length encoding of a label map (MASK_RLE): a sequence of (value, run) byte pairs,
/// run in [1, 255], covering the labels in row-major order; longer runs are split. A
/// 480 x 270 mask of a few people takes a few kilobytes instead of 130.
std::vector<uint8_t> EncodeMaskRle(const std::vector<uint8_t>& labels);
/// Decodes EncodeMaskRle's bytes, expecting exactly `expected` labels.
/// @throws MalformedSample naming "labels" for an odd byte count, a zero run, or a decoded
/// length other than `expected` (checked before anything beyond it is allocated).
std::vector<uint8_t> DecodeMaskRle(const uint8_t* bytes, size_t count, size_t expected, const std::string& type);

/// Checks a MaskMessage: sizes (mask in [1, 65535], full size >= mask size), at most 255
/// people, labels.size() == width * height, every label <= person count, a finite positive
/// falloff_px.
/// @throws MalformedSample naming the first inconsistent field.
void ValidateMask(const MaskMessage& message);
/// @throws MalformedSample when the message fails ValidateMask or its full size cannot be
/// recovered from the wire's scale; std::invalid_argument for a node id too long.
Owned<tcap_VisibilityMask> ToWire(const MaskMessage& message);
/// Copies and checks a received mask (decoding its labels; MASK_DEFLATE is refused).
/// @throws MalformedSample naming the field (encoding, scale, labels, falloff_radius,
/// falloff_power, ...).
MaskMessage FromWire(const tcap_VisibilityMask& sample);

/// Calibration of one camera; `header.camera_id` is the key (its index in the rig).
/// @throws std::invalid_argument for names too long for the wire.
Owned<tcap_CameraCalibration> ToWire(const Camera& camera, const Header& header);
/// @throws MalformedSample naming the camera id when the values do not make a valid Camera.
Camera FromWire(const tcap_CameraCalibration& sample);

/// Latency percentiles of one pipeline stage over a report interval.
struct StageLatency {
  std::string name;
  double p50_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
  uint32_t count = 0;

  bool operator==(const StageLatency&) const = default;
};

/// A named counter or gauge (queue depth, per-camera late count, ...).
using NamedCount = std::pair<std::string, uint64_t>;

/// One camera's live calibration check (see CameraCheck in the IDL, calibration/check).
struct CameraCheckHealth {
  std::string camera;
  double median_px = 0, p90_px = 0, shift_px = 0;  ///< newest window's residuals (NaN: none)
  uint32_t count = 0;
  bool moved = false;
  int64_t moved_at_frame = -1;

  bool operator==(const CameraCheckHealth&) const = default;
};

/// One node's health report (see NodeHealth in the IDL).
struct HealthReport {
  std::string node_id;
  std::string role;
  int64_t send_time_ns = 0;
  uint64_t last_frame_id = 0;
  uint64_t frames = 0;
  double fps = 0;
  std::vector<StageLatency> stages;
  std::vector<NamedCount> queue_depths;
  uint64_t dropped = 0;
  uint64_t late = 0;
  std::vector<NamedCount> counters;
  std::vector<CameraCheckHealth> calibration;  ///< fusion's calibration check, rig order (empty: none)
  /// Frames the node never finished: an edge's frames not published (overload policy),
  /// fusion's frame ids never assembled.
  uint64_t frames_lost = 0;
};

/// @throws std::invalid_argument for names too long for the wire (ids and camera names 63,
/// others 31).
Owned<tcap_NodeHealth> ToWire(const HealthReport& report);
/// Copies a health report.
HealthReport FromWire(const tcap_NodeHealth& sample);

}  // namespace tcap::dds
