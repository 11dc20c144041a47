#pragma once
/// @file QoS presets, one per kind of tcap topic, chosen so that the system degrades by
/// dropping stale data instead of blocking (DESIGN.md section 2, "nothing blocks forever").
///
/// | preset             | reliability            | durability      | history     | extra                        |
/// |--------------------|------------------------|-----------------|-------------|------------------------------|
/// | kCalibration       | reliable               | transient-local | keep-last 1 |                              |
/// | kDetections        | reliable, block <=20ms | transient-local | keep-last 4 |                              |
/// | kSkeletons         | reliable, block <=20ms | volatile        | keep-last 4 |                              |
/// | kPartObservations  | reliable, block <=20ms | volatile        | keep-last 4 |                              |
/// | kBodyModels        | reliable, block <=20ms | volatile        | keep-last 8 |                              |
/// | kMasks             | best-effort            | volatile        | keep-last 1 |                              |
/// | kHealth            | best-effort            | volatile        | keep-last 1 | deadline 3 s, liveliness 3 s |
///
/// Why:
/// - Calibration changes rarely and every node needs it whenever it starts: transient-local
///   makes the writer (Cyclone keeps the data in the writer, there is no durability service)
///   replay the newest sample per camera to readers that join later; keep-last 1 because
///   only the current calibration matters.
/// - Detections, skeletons and part observations feed per-frame algorithms: losing one
///   costs a view of a frame, so they are reliable; keep-last 4 (per camera instance where
///   keyed) absorbs a few frames of jitter at 30 fps, and a slow reader then loses the
///   oldest frames rather than stalling the writer. A writer blocks at most 20 ms (less than
///   a frame at 30 fps) when its resend buffer is full; then Writer::Write reports the
///   sample as dropped instead of holding up the pipeline. Detections are also
///   transient-local: discovery is not symmetric, so an edge may see the fusion reader a
///   moment before the reader sees the edge, and the first frames would be lost; a
///   (re)starting fusion node likewise gets each camera's last 4 frames.
/// - Body models are the system's output (recorders, viewers): reliable, a little deeper.
/// - Masks are the largest samples (a label image per view) and only the newest one is
///   useful (edges apply it to the next frame): best-effort keep-last 1 means no
///   retransmissions and no acknowledgement flow control, so a lost or slow mask never
///   delays the small reliable samples sharing the network and the node.
/// - Health is a 1 Hz report of which only the latest matters: best-effort keep-last 1.
///   A 3 s deadline lets the monitor see a node that stopped reporting (requested deadline
///   missed) and automatic liveliness with a 3 s lease reports a node whose process died.
///   Writers and readers of a topic use the same preset so the offered/requested deadline
///   and liveliness are always compatible.

#include <dds/dds.h>

#include <string_view>

namespace tcap::dds {

/// The named QoS presets (see the table above).
enum class QosPreset {
  kCalibration,       ///< reliable, transient-local, keep-last 1
  kDetections,        ///< reliable, transient-local, keep-last 4
  kSkeletons,         ///< reliable, volatile, keep-last 4
  kPartObservations,  ///< reliable, volatile, keep-last 4
  kBodyModels,        ///< reliable, volatile, keep-last 8
  kMasks,             ///< best-effort, keep-last 1
  kHealth,            ///< best-effort, keep-last 1, deadline and liveliness 3 s
};

/// Longest a reliable writer of a per-frame topic blocks on a full resend buffer.
inline constexpr dds_duration_t kMaxBlockingTime = DDS_MSECS(20);
/// Health topic deadline and liveliness lease (three report periods).
inline constexpr dds_duration_t kHealthDeadline = DDS_SECS(3);

/// Owns a dds_qos_t. Copyable (dds_copy_qos) so a preset can be tweaked per use.
class Qos {
 public:
  /// An empty QoS (every policy at Cyclone's default).
  Qos();
  /// Frees the policies.
  ~Qos();
  /// A deep copy of `other`.
  Qos(const Qos& other);
  /// Replaces this QoS by a deep copy of `other`.
  Qos& operator=(const Qos& other);
  /// Takes `other`'s policies; `other` is left empty.
  Qos(Qos&& other) noexcept;
  /// Takes `other`'s policies; `other` is left empty.
  Qos& operator=(Qos&& other) noexcept;

  /// For the dds_qset_* / dds_create_* C calls.
  dds_qos_t* get() { return qos_; }
  /// For the dds_qget_* C calls.
  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// The QoS of `preset`, for readers and writers alike.
Qos MakeQos(QosPreset preset);

/// The preset's name as written in the table ("calibration", "detections", ...).
std::string_view PresetName(QosPreset preset);

}  // namespace tcap::dds
