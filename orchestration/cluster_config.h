#pragma once
/// @file The cluster description: one YAML file saying which cameras a rig has, where each
/// edge and the fusion node run, which DDS profile connects them and what each camera's
/// source is. `tcap cluster` runs it locally; `tcap cluster render` turns it into
/// deployment files, so those never drift from the config.

#include <cstdint>
#include <string>
#include <vector>

namespace tcap {

/// Where an edge's frames come from.
struct CameraSourceConfig {
  enum class Kind { kReplay, kSynthetic };
  Kind kind = Kind::kSynthetic;
  std::string detections;  ///< kReplay: a detection folder (as for `tcap replay`)
};

/// One camera and its edge node.
struct CameraNodeConfig {
  std::string id;                 ///< camera name (calibration key, or "0".. for synthetic rigs)
  std::string host = "localhost"; ///< machine the edge runs on
  CameraSourceConfig source;
};

/// The synthetic world that stands in for a rig (common/synthetic/world.h).
struct SyntheticRigConfig {
  int cameras = 8;
  int people = 4;
  uint64_t seed = 1;
};

/// The synthetic total-capture world (common/synthetic/total_motion.h) as the rig:
/// `rig: {synthetic_total: {scenario: NAME, seed: N, cameras: K}}`. Its people carry
/// hands and faces, so it is the rig that can run hand/face bootstrapping (`parts`).
struct SyntheticTotalRigConfig {
  std::string scenario;        ///< a TotalScenarioNames() name ("gestures", "interaction", ...)
  uint64_t seed = 1;
  int cameras = 0;             ///< the rig's camera count: the scenario's own unless given
  bool cameras_given = false;  ///< `cameras` was set in the config (passed as an override)
};

/// A whole rig. Paths are resolved against the config file's folder when loaded.
struct ClusterConfig {
  std::string name;
  double fps = 25.0;
  int64_t frames = -1;           ///< frames to run (-1: the sources' length)
  std::string calibration;       ///< calibration file; empty for a synthetic rig
  bool synthetic = false;        ///< the rig is the synthetic world below
  SyntheticRigConfig synthetic_rig;
  bool synthetic_total = false;  ///< the rig is the synthetic total world below
  SyntheticTotalRigConfig synthetic_total_rig;
  std::vector<CameraNodeConfig> cameras;
  std::string fusion_host = "localhost";
  double deadline_ms = 40.0;     ///< fusion frame-assembly deadline
  /// `fit:` (top level) or `fusion.fit:`: fusion fits SMPL-X bodies with the edges' hand and
  /// face observations and writes <out>/smpl (tcap-fusion --fit). Default false.
  bool fit = false;
  /// `parts: off|sync|pipelined` (top level): the edges' hand and face bootstrapping
  /// (tcap-edge --parts). Anything but "off" needs a synthetic_total rig for now.
  std::string parts = "off";
  /// `skeleton_deadline_ms:` (top level): sync parts wait at most this long for a frame's
  /// skeletons from fusion (tcap-edge --skeleton-deadline-ms). Default 40.
  double skeleton_deadline_ms = 40.0;
  std::string metrics = "127.0.0.1:9464";  ///< fusion's Prometheus endpoint ("" = off)
  int dds_domain = 0;
  std::string dds_config = "loopback";     ///< "loopback", "lan-unicast" or an XML file
  std::vector<std::string> dds_peers;      ///< unicast peers for lan-unicast
  std::string image = "tcap";              ///< container image name prefix (render)

  /// Whether the rig is a generated world (no calibration or data files to bring).
  bool SyntheticWorld() const { return synthetic || synthetic_total; }
};

/// Loads and checks a cluster YAML file.
/// @throws IoError naming the file and the offending key, with what was expected.
ClusterConfig LoadClusterConfig(const std::string& path);

}  // namespace tcap
