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
  /// kVideo and kImages run the body detector on the camera's frames (tcap-edge --video /
  /// --images; COCO17 detections, so fusion runs with --layout COCO17).
  enum class Kind { kReplay, kSynthetic, kVideo, kImages };
  Kind kind = Kind::kSynthetic;
  std::string detections;  ///< kReplay: a detection folder (as for `tcap replay`)
  std::string frames;      ///< kVideo: a video file; kImages: an image folder or printf pattern
  /// kVideo, kImages: `offset:` rig frame f is the input's frame f + offset (synchronises
  /// cameras that were not started together; tcap-edge --offset).
  int offset = 0;

  bool FromFrames() const { return kind == Kind::kVideo || kind == Kind::kImages; }
};

/// `detectors: {body: 256|384x640, hand: full|lite, palm: true, palm_model: handdetect-128,
/// track: true, search_interval: 2, models: DIR}`: the backends of edges whose source is a camera's
/// frames (video or images).
struct DetectorsConfig {
  std::string body = "256";  ///< MoveNet MultiPose input (tcap-edge --body-model)
  /// The hand landmark model (handlandmark-full or -lite) of the part stage on camera
  /// frames (tcap-edge --hand-model).
  std::string hand = "full";
  bool palm = true;        ///< palm detector in hand RoIs (tcap-edge --no-palm when false)
  std::string palm_model = "handdetect-128";  ///< HandBackendOptions::palm_model (tcap-edge --palm-model)
  bool track = true;       ///< hands and faces tracked from frame to frame (tcap-edge --no-track)
  int search_interval = 2; ///< frames between searches of an empty hand or face RoI (--search-interval)
  std::string models;        ///< tcap models import's folder (tcap-edge --models); empty: the edge's default
};

/// One camera and its edge node.
struct CameraNodeConfig {
  std::string id;                 ///< camera name (calibration key, or "0".. for synthetic rigs)
  std::string host = "localhost"; ///< machine the edge runs on
  CameraSourceConfig source;
};

/// The synthetic world that stands in for a rig (synthetic/world.h).
struct SyntheticRigConfig {
  int cameras = 8;
  int people = 4;
  uint64_t seed = 1;
};

/// The synthetic total-capture world (synthetic/total_motion.h) as the rig:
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
  DetectorsConfig detectors;
  /// Whether the edges detect on camera frames (every camera's source is video or images).
  /// Such a rig is recorded: fusion takes every frame whole (tcap-fusion --recorded) and the
  /// edges advance on its acknowledgements (tcap-edge --paced), however slow detection is.
  bool FromFrames() const { return !cameras.empty() && cameras.front().source.FromFrames(); }
  /// The layout edges on camera frames send: BODY25 when the part stage or the fit needs it
  /// (their RoIs and the body model read BODY_25 joints), else MoveNet's own COCO17.
  std::string FrameLayout() const { return parts != "off" || fit ? "BODY25" : "COCO17"; }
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
  /// `fusion.metrics_token_file: FILE`: the token scrapes present (tcap-fusion
  /// --metrics-token-file); required when `metrics` is off loopback.
  std::string metrics_token_file;
  /// `fusion.viewer_token_file: FILE`: the viewer's token (--viewer-token-file); required
  /// when `viewer` is off loopback.
  std::string viewer_token_file;
  /// `fusion.vmc: HOST:PORT`: fusion streams the fitted people with VMC (needs fit; "" = off).
  std::string vmc;
  /// `fusion.viewer: HOST:PORT`: fusion serves the live 3D web viewer there ("" = off).
  std::string viewer;
  int dds_domain = 0;
  std::string dds_config = "loopback";     ///< "loopback", "lan-unicast" or an XML file
  std::vector<std::string> dds_peers;      ///< unicast peers for lan-unicast
  std::string image = "tcap";              ///< container image name prefix (render)
  /// `security: DIR`: the folder `tcap security init` wrote for this rig; every node runs
  /// with DDS Security from DIR/<node> (tcap-edge/tcap-fusion --security). Empty: off.
  std::string security;

  /// Whether the rig is a generated world (no calibration or data files to bring).
  bool SyntheticWorld() const { return synthetic || synthetic_total; }
};

/// Loads and checks a cluster YAML file.
/// @throws IoError naming the file and the offending key, with what was expected.
ClusterConfig LoadClusterConfig(const std::string& path);

}  // namespace tcap
