#pragma once
/// @file The constants of the recording file layout (idl/proto/recording.proto explains
/// the layout) and exact conversions between tcap's in-memory types and the messages.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/geometry/camera.h"
#include "common/parts/part_observation.h"
#include "common/skeleton/detections.h"
#include "common/skeleton/layout.h"
#include "idl/proto/recording.pb.h"

namespace tcap {

/// The first 8 bytes of every recording. The digit is the major file layout: a reader
/// refuses any other, since framing itself may differ.
inline constexpr std::string_view kRecordingMagic = "TCAPREC1";
/// The last 8 bytes of a recording that was closed properly (after the Index offset).
inline constexpr std::string_view kRecordingFooterMagic = "TCAPIDX1";
/// Footer size: the Index record's byte offset (uint64, little-endian) plus the footer magic.
inline constexpr std::uint64_t kRecordingFooterBytes = 16;
/// Header.format_version this code writes, and the newest it reads.
inline constexpr std::uint32_t kRecordingFormatVersion = 1;
/// Largest record accepted (64 MiB). A BODY25 sample with the most candidates
/// kMaxCandidatesPerJoint allows is under 1 MiB, so a larger byte count is corruption; the
/// bound also lets a reader without an index tell a corrupt length from a cut file.
inline constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{64} << 20;

/// Largest sample record (detections, skeletons, part observations) a reader accepts: a
/// sample is under 1 MiB even with kMaxCandidatesPerJoint candidates on every joint, so a
/// larger byte count is a corrupt length. Only the index (written at close) may be larger, up
/// to kMaxRecordBytes; the bound lets a scan tell a corrupt length in the middle of a file
/// from the last record cut by a crash.
inline constexpr std::uint64_t kMaxSampleRecordBytes = std::uint64_t{16} << 20;

/// Copies a camera into its message; every double is copied, never recomputed.
void CameraToProto(const Camera& camera, recording::Camera* out);
/// Builds a Camera from its message.
/// @throws IoError "<where>: camera 'name': <field> has n values, expected m" for a wrong
/// value count, with the Camera constructor's reason for an invalid K or rotation, and as
/// CheckCameraRanges for values outside physical ranges.
Camera CameraFromProto(const recording::Camera& in, const std::string& where);

/// Copies a skeleton layout into its message.
void LayoutToProto(const SkeletonLayout& layout, recording::Layout* out);
/// Builds a layout from its message. @throws IoError "<where>: layout 'name': <reason>"
/// when the stored layout is inconsistent (SkeletonLayout::Validate()) or carries the name
/// of a built-in layout (FindLayout: "BODY25", ...) with other joints or limbs.
SkeletonLayout LayoutFromProto(const recording::Layout& in, const std::string& where);

/// Fills `out`'s joints, pafs and occupancy priors (tau per candidate, tau_person_ids) from
/// `detections` (other fields untouched). Doubles are copied bit for bit.
void ViewDetectionsToProto(const ViewDetections& detections, recording::BodyDetections* out);
/// Builds ViewDetections from a message, checking its shape against `layout`.
/// @throws IoError "<where>: <what is inconsistent>" for wrong joint, limb, row, column or
/// value counts, non-finite pixels, scores or PAF entries outside [0, kMaxDetectionScore]
/// (NaN included; the text reader's bounds), tau values outside [0, 1], or any other
/// DetectionsShapeError (a candidate whose tau count differs from tau_person_ids').
ViewDetections ViewDetectionsFromProto(const recording::BodyDetections& in, const SkeletonLayout& layout,
                                       const std::string& where);

/// Copies a 3D skeleton (id and per-joint x, y, z, confidence) into its message.
void SkeletonToProto(const Skeleton3D& skeleton, recording::Person* out);
/// Builds a 3D skeleton from its message (always well-formed: every joint has 4 values).
/// Values are returned bit for bit, NaN included: skeletons are fusion's output, recorded
/// as published, and no reader feeds them back into the algorithms.
Skeleton3D SkeletonFromProto(const recording::Person& in);

/// Why `part` cannot be recorded, or nothing: a BodyPart outside the enumeration, a
/// keypoint count other than BodyPartKeypointCount(part), or a regressed pose that is
/// neither empty nor 45 values. Values are not range-checked: recordings store them as
/// written, bit for bit.
std::optional<std::string> PartShapeError(const PartObservation& part);
/// Copies a part observation (all but `view`, which is its sample's camera index) into its
/// message; every double is copied bit for bit, the orientation always as 3 values.
/// The part must have no PartShapeError.
void PartObservationToProto(const PartObservation& part, recording::PartObservation* out);
/// Builds a part observation of view `view` from its message.
/// @throws IoError "<where>: <field>: <what is wrong>" for an unknown part kind, a keypoint
/// count that does not fit the part, a pose that is neither empty nor 45 values, or an
/// orientation that is neither empty (read as zero) nor 3 values. Values are returned bit
/// for bit (PartShapeError).
PartObservation PartObservationFromProto(const recording::PartObservation& in, int view, const std::string& where);

}  // namespace tcap
