#include "orchestration/cluster/cluster_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include "common/io/host_port.h"
#include "common/io/http_access.h"
#include "common/io/io_error.h"
#include "common/io/io_util.h"
#include "fusion/export/vmc_sender.h"
#include "synthetic/total_motion.h"

namespace tcap {
namespace {

class ConfigReader {
 public:
  explicit ConfigReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw IoError(path_ + ": " + key + ": " + what);
  }

  template <typename T>
  T Get(const YAML::Node& node, const std::string& key, const std::string& where, T fallback) const {
    const YAML::Node value = node[key];
    if (!value) return fallback;
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      Fail(where + key, "expected " + Expected<T>() + ", found '" + YAML::Dump(value) + "'");
    }
  }

  std::string Resolve(const std::string& relative) const {
    if (relative.empty()) return relative;
    const std::filesystem::path p(relative);
    if (p.is_absolute()) return relative;
    return (std::filesystem::path(path_).parent_path() / p).lexically_normal().string();
  }

 private:
  template <typename T>
  static std::string Expected() {
    if constexpr (std::is_same_v<T, std::string>) return "a string";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else if constexpr (std::is_same_v<T, bool>) return "true or false";
    else return "an integer";
  }
  std::string path_;
};

/// `rig.synthetic_total: {scenario, seed, cameras}`.
void ReadSyntheticTotalRig(const ConfigReader& r, const YAML::Node& s, ClusterConfig* c) {
  const std::string where = "rig.synthetic_total.";
  if (!s.IsMap()) r.Fail("rig.synthetic_total", "expected {scenario: NAME, seed: N, cameras: K}");
  for (const auto& kv : s)
    if (const std::string key = kv.first.as<std::string>(); key != "scenario" && key != "seed" && key != "cameras")
      r.Fail(where + key, "unknown key (expected scenario, seed or cameras)");
  const std::vector<std::string> names = TotalScenarioNames();
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  SyntheticTotalRigConfig& t = c->synthetic_total_rig;
  c->synthetic_total = true;
  t.scenario = r.Get<std::string>(s, "scenario", where, "");
  if (t.scenario.empty()) r.Fail(where + "scenario", "missing: one of " + known);
  if (std::find(names.begin(), names.end(), t.scenario) == names.end())
    r.Fail(where + "scenario", "unknown scenario '" + t.scenario + "' (expected one of " + known + ")");
  t.seed = r.Get<uint64_t>(s, "seed", where, t.seed);
  t.cameras_given = static_cast<bool>(s["cameras"]);
  t.cameras = r.Get<int>(s, "cameras", where, MakeTotalScenario(t.scenario, t.seed).camera_count);
  if (t.cameras < 2 || t.cameras > 64) r.Fail(where + "cameras", "must be 2..64");
}

/// `fit` (top level or fusion.fit), `parts` and `skeleton_deadline_ms`.
void ReadPartsAndFit(const ConfigReader& r, const YAML::Node& root, ClusterConfig* c) {
  const YAML::Node fusion = root["fusion"];
  const bool top_fit = static_cast<bool>(root["fit"]), fusion_fit = fusion && fusion["fit"];
  if (top_fit) c->fit = r.Get<bool>(root, "fit", "", c->fit);
  if (fusion_fit) {
    const bool f = r.Get<bool>(fusion, "fit", "fusion.", c->fit);
    if (top_fit && f != c->fit) r.Fail("fusion.fit", "disagrees with the top-level fit: give fit once");
    c->fit = f;
  }
  c->parts = r.Get<std::string>(root, "parts", "", c->parts);
  if (c->parts == "false") c->parts = "off";  // an unquoted `off` may come back as YAML 1.1's false
  if (c->parts != "off" && c->parts != "sync" && c->parts != "pipelined")
    r.Fail("parts", "expected off, sync or pipelined, found '" + c->parts + "'");
  if (c->parts != "off" && !c->synthetic_total && !c->FromFrames())
    r.Fail("parts", "'" + c->parts + "' needs a part source: a rig.synthetic_total rig or cameras on video or "
                    "image frames; use off");
  c->skeleton_deadline_ms = r.Get<double>(root, "skeleton_deadline_ms", "", c->skeleton_deadline_ms);
  if (!(c->skeleton_deadline_ms >= 0 && c->skeleton_deadline_ms <= 10000))
    r.Fail("skeleton_deadline_ms", "must be in [0, 10000] (ms)");
}

/// `detectors: {body, hand, palm, track, search_interval, models}`.
void ReadDetectors(const ConfigReader& r, const YAML::Node& d, ClusterConfig* c) {
  if (!d.IsMap())
    r.Fail("detectors", "expected {body: 256|384x640, hand: full|lite, palm: BOOL, palm_model: NAME, track: BOOL, "
                        "search_interval: N, models: DIR}");
  static const std::set<std::string> kKeys = {"body", "hand", "palm", "palm_model", "track", "search_interval", "models"};
  for (const auto& kv : d)
    if (const std::string key = kv.first.as<std::string>(); !kKeys.count(key))
      r.Fail("detectors." + key, "unknown key (expected body, hand, palm, palm_model, track, search_interval or models)");
  DetectorsConfig& k = c->detectors;
  k.body = r.Get<std::string>(d, "body", "detectors.", k.body);
  if (k.body != "256" && k.body != "384x640")
    r.Fail("detectors.body", "expected 256 or 384x640 (MoveNet MultiPose input), found '" + k.body + "'");
  k.hand = r.Get<std::string>(d, "hand", "detectors.", k.hand);
  if (k.hand != "full" && k.hand != "lite") r.Fail("detectors.hand", "expected full or lite, found '" + k.hand + "'");
  k.palm = r.Get<bool>(d, "palm", "detectors.", k.palm);
  k.palm_model = r.Get<std::string>(d, "palm_model", "detectors.", k.palm_model);
  if (k.palm_model != "handdetect-128" && k.palm_model != "handdetect-192" && k.palm_model != "handdetect")
    r.Fail("detectors.palm_model", "expected handdetect-128, handdetect-192 or handdetect, found '" + k.palm_model + "'");
  k.track = r.Get<bool>(d, "track", "detectors.", k.track);
  k.search_interval = r.Get<int>(d, "search_interval", "detectors.", k.search_interval);
  if (k.search_interval < 1)
    r.Fail("detectors.search_interval", "expected a number of frames >= 1, found " + std::to_string(k.search_interval));
  k.models = r.Resolve(r.Get<std::string>(d, "models", "detectors.", k.models));
}

/// The top level is a mapping of known keys only.
void CheckTopLevelKeys(const ConfigReader& r, const YAML::Node& root) {
  if (!root.IsMap()) r.Fail("(top level)", "expected a mapping with name, rig, cameras, fusion, dds");
  static const std::set<std::string> kKeys = {"name", "fps",   "frames", "rig",   "cameras",
                                              "fusion", "dds", "image",  "fit",   "parts",
                                              "skeleton_deadline_ms", "detectors", "security"};
  for (const auto& kv : root)
    if (!kKeys.count(kv.first.as<std::string>()))
      r.Fail(kv.first.as<std::string>(), "unknown key (expected one of name, fps, frames, rig, cameras, fusion, dds, "
                                         "image, fit, parts, skeleton_deadline_ms, detectors, security)");
}

/// `rig:`: a calibration file, rig.synthetic or rig.synthetic_total.
void ReadRig(const ConfigReader& r, const YAML::Node& root, ClusterConfig* config) {
  ClusterConfig& c = *config;
  const YAML::Node rig = root["rig"];
  if (!rig || !rig.IsMap())
    r.Fail("rig", "missing: give rig.calibration (a file), rig.synthetic or rig.synthetic_total");
  if (rig["synthetic"] && rig["synthetic_total"]) r.Fail("rig", "give rig.synthetic or rig.synthetic_total, not both");
  if (rig["synthetic_total"]) {
    ReadSyntheticTotalRig(r, rig["synthetic_total"], &c);
  } else if (rig["synthetic"]) {
    const YAML::Node s = rig["synthetic"];
    c.synthetic = true;
    c.synthetic_rig.cameras = r.Get<int>(s, "cameras", "rig.synthetic.", c.synthetic_rig.cameras);
    c.synthetic_rig.people = r.Get<int>(s, "people", "rig.synthetic.", c.synthetic_rig.people);
    c.synthetic_rig.seed = r.Get<uint64_t>(s, "seed", "rig.synthetic.", c.synthetic_rig.seed);
    if (c.synthetic_rig.cameras < 2 || c.synthetic_rig.cameras > 64) r.Fail("rig.synthetic.cameras", "must be 2..64");
    if (c.synthetic_rig.people < 1 || c.synthetic_rig.people > 10) r.Fail("rig.synthetic.people", "must be 1..10");
  } else {
    c.calibration = r.Resolve(r.Get<std::string>(rig, "calibration", "rig.", ""));
    if (c.calibration.empty()) r.Fail("rig", "give rig.calibration (a file), rig.synthetic or rig.synthetic_total");
  }
}

/// A camera's `source:`: recorded detections, camera frames (video, images, offset) or synthetic.
void ReadCameraSource(const ConfigReader& r, const YAML::Node& source, const std::string& where, bool synthetic_world,
                      CameraSourceConfig* out) {
  if (source && source["replay"]) {
    out->kind = CameraSourceConfig::Kind::kReplay;
    out->detections = r.Resolve(r.Get<std::string>(source, "replay", where + "source.", ""));
  } else if (source && (source["video"] || source["images"])) {
    const bool video = static_cast<bool>(source["video"]);
    out->kind = video ? CameraSourceConfig::Kind::kVideo : CameraSourceConfig::Kind::kImages;
    out->frames = r.Resolve(r.Get<std::string>(source, video ? "video" : "images", where + "source.", ""));
    if (out->frames.empty())
      r.Fail(where + "source." + (video ? "video" : "images"), video ? "expected a video file" : "expected a folder");
    out->offset = r.Get<int>(source, "offset", where + "source.", 0);
    if (out->offset < 0) r.Fail(where + "source.offset", "must be >= 0 (frames to skip at the input's start)");
  } else if (source && source["synthetic"]) {
    out->kind = CameraSourceConfig::Kind::kSynthetic;
  } else if (source) {
    r.Fail(where + "source", "expected {replay: FOLDER}, {video: FILE}, {images: FOLDER} or {synthetic: true}");
  } else if (!synthetic_world) {
    r.Fail(where + "source", "missing: a camera of a calibrated rig needs {replay: FOLDER}, {video: FILE} or "
                             "{images: FOLDER}");
  }
}

/// `cameras:` (or every camera of a synthetic world), checked against the rig.
/// What a name, a host and an image may hold: they are pasted into container files and node
/// command lines, so quotes, spaces and newlines must never reach them.
enum class Token { kName, kHost, kImage };

void RequireToken(const ConfigReader& r, const std::string& key, const std::string& value, Token kind) {
  static const std::regex kName(R"([A-Za-z0-9][A-Za-z0-9._-]{0,62})");
  static const std::regex kHost(R"([A-Za-z0-9.:\[\]-]{1,253})");
  static const std::regex kImage(R"([A-Za-z0-9][A-Za-z0-9._/:@-]{0,254})");
  const std::regex& form = kind == Token::kName ? kName : kind == Token::kHost ? kHost : kImage;
  if (std::regex_match(value, form)) return;
  const char* allowed = kind == Token::kName    ? "letters, digits, '.', '_' and '-' (up to 63, starting with a letter or digit)"
                        : kind == Token::kHost ? "a host name or IP address (letters, digits, '.', ':', '-', '[', ']')"
                                               : "an image reference (letters, digits, '.', '_', '/', ':', '@', '-')";
  r.Fail(key, "'" + value + "' is not allowed: use " + allowed);
}

void ReadCameras(const ConfigReader& r, const YAML::Node& root, ClusterConfig* config) {
  ClusterConfig& c = *config;
  const YAML::Node cameras = root["cameras"];
  if (cameras && !cameras.IsSequence()) r.Fail("cameras", "expected a list of {id, host, source}");
  std::set<std::string> ids;
  for (size_t i = 0; cameras && i < cameras.size(); ++i) {
    const YAML::Node cam = cameras[i];
    const std::string where = "cameras[" + std::to_string(i) + "].";
    CameraNodeConfig node;
    node.id = r.Get<std::string>(cam, "id", where, "");
    if (node.id.empty()) r.Fail(where + "id", "missing camera id");
    RequireToken(r, where + "id", node.id, Token::kName);
    if (!ids.insert(node.id).second) r.Fail(where + "id", "camera '" + node.id + "' listed twice");
    node.host = r.Get<std::string>(cam, "host", where, node.host);
    RequireToken(r, where + "host", node.host, Token::kHost);
    ReadCameraSource(r, cam["source"], where, c.SyntheticWorld(), &node.source);
    if (c.SyntheticWorld() && node.source.kind != CameraSourceConfig::Kind::kSynthetic)
      r.Fail(where + "source", "a synthetic rig's cameras take synthetic sources");
    // Recorded detections and camera frames (through the body detector) in one fusion
    // would mix two detectors' scores and, without parts or fit, two layouts.
    if (!c.cameras.empty() && node.source.FromFrames() != c.cameras.front().source.FromFrames())
      r.Fail(where + "source", "mixes recorded detections with camera frames: give every camera the same kind of "
                               "source");
    c.cameras.push_back(node);
  }
  const int world_cameras = c.synthetic_total ? c.synthetic_total_rig.cameras : c.synthetic_rig.cameras;
  if (c.SyntheticWorld() && c.cameras.empty()) {  // every camera of the synthetic rig, on this host
    for (int i = 0; i < world_cameras; ++i) c.cameras.push_back({std::to_string(i), "localhost", {}});
  }
  if (c.cameras.empty()) r.Fail("cameras", "no camera: list the rig's cameras with their sources");
  if (c.SyntheticWorld()) {
    for (const auto& cam : c.cameras) {
      const bool number = !cam.id.empty() && cam.id.size() < 6 && cam.id.find_first_not_of("0123456789") == std::string::npos;
      if (!number || std::stoi(cam.id) >= world_cameras)
        r.Fail("cameras", "synthetic camera ids are 0.." + std::to_string(world_cameras - 1) + ", got '" +
                              cam.id + "'");
    }
  }
}

/// `dds:`: domain, profile and unicast peers.
void ReadDds(const ConfigReader& r, const YAML::Node& dds, ClusterConfig* config) {
  ClusterConfig& c = *config;
  c.dds_domain = r.Get<int>(dds, "domain", "dds.", c.dds_domain);
  c.dds_config = r.Get<std::string>(dds, "config", "dds.", c.dds_config);
  if (c.dds_config != "loopback" && c.dds_config != "lan-unicast") c.dds_config = r.Resolve(c.dds_config);
  if (const YAML::Node peers = dds["peers"]) {
    if (!peers.IsSequence()) r.Fail("dds.peers", "expected a list of host names or addresses");
    for (const auto& p : peers) c.dds_peers.push_back(p.as<std::string>());
  }
  if (c.dds_domain < 0 || c.dds_domain > 232) r.Fail("dds.domain", "must be 0..232 (Cyclone's port mapping)");
  if (c.dds_config == "lan-unicast" && c.dds_peers.empty())
    r.Fail("dds.peers", "lan-unicast needs the peers (every host of the cluster)");
}

// The checks of LoadClusterConfig on the parsed document.
ClusterConfig ReadClusterConfig(const std::string& path, const YAML::Node& root) {
  const ConfigReader r(path);
  CheckTopLevelKeys(r, root);

  ClusterConfig c;
  c.name = r.Get<std::string>(root, "name", "", "");
  if (c.name.empty()) r.Fail("name", "missing: give the cluster a name (used for containers and outputs)");
  RequireToken(r, "name", c.name, Token::kName);
  c.fps = r.Get<double>(root, "fps", "", c.fps);
  if (!(c.fps > 0 && c.fps <= 1000)) r.Fail("fps", "must be in (0, 1000]");
  c.frames = r.Get<int64_t>(root, "frames", "", c.frames);
  c.image = r.Get<std::string>(root, "image", "", c.image);
  RequireToken(r, "image", c.image, Token::kImage);

  ReadRig(r, root, &c);
  ReadCameras(r, root, &c);
  if (const YAML::Node fusion = root["fusion"]) {
    c.fusion_host = r.Get<std::string>(fusion, "host", "fusion.", c.fusion_host);
    RequireToken(r, "fusion.host", c.fusion_host, Token::kHost);
    c.deadline_ms = r.Get<double>(fusion, "deadline_ms", "fusion.", c.deadline_ms);
    c.metrics = r.Get<std::string>(fusion, "metrics", "fusion.", c.metrics);
    c.vmc = r.Get<std::string>(fusion, "vmc", "fusion.", c.vmc);
    c.viewer = r.Get<std::string>(fusion, "viewer", "fusion.", c.viewer);
    c.metrics_token_file = r.Resolve(r.Get<std::string>(fusion, "metrics_token_file", "fusion.", ""));
    c.viewer_token_file = r.Resolve(r.Get<std::string>(fusion, "viewer_token_file", "fusion.", ""));
    const std::optional<HostPort> metrics = ParseHostPort(c.metrics);
    if (!c.metrics.empty() && !metrics) r.Fail("fusion.metrics", "expected HOST:PORT, found '" + c.metrics + "'");
    if (metrics && metrics->port != 0 && c.metrics_token_file.empty() && !IsLoopbackAddress(c.metrics))
      r.Fail("fusion.metrics", "'" + c.metrics + "' is reachable from the network: give fusion.metrics_token_file "
                               "(a file with the scrape token) or bind to 127.0.0.1");
    if (!c.viewer.empty() && c.viewer_token_file.empty() && !IsLoopbackAddress(c.viewer))
      r.Fail("fusion.viewer", "'" + c.viewer + "' is reachable from the network: give fusion.viewer_token_file "
                              "or bind to 127.0.0.1");
    if (!(c.deadline_ms >= 0)) r.Fail("fusion.deadline_ms", "must be >= 0");
  }
  if (const YAML::Node detectors = root["detectors"]) ReadDetectors(r, detectors, &c);
  ReadPartsAndFit(r, root, &c);
  if (!c.vmc.empty() && !c.fit) r.Fail("fusion.vmc", "streams the fitted bodies: set fit: true");
  if (!c.vmc.empty()) {
    try {
      exporter::ParseVmcAddress(c.vmc);
    } catch (const std::invalid_argument& e) {
      r.Fail("fusion.vmc", e.what());
    }
  }
  if (const YAML::Node dds = root["dds"]) ReadDds(r, dds, &c);
  c.security = r.Resolve(r.Get<std::string>(root, "security", "", ""));
  return c;
}

}  // namespace

ClusterConfig LoadClusterConfig(const std::string& path) {
  // A folder or a device (/dev/zero) would be read forever; no cluster config is 1 MiB.
  detail::RequireRegularFile(path, std::uintmax_t{1} << 20, "cluster config");
  try {
    return ReadClusterConfig(path, YAML::LoadFile(path));
  } catch (const YAML::BadFile&) {
    throw IoError(path + ": cannot open the cluster config");
  } catch (const YAML::Exception& e) {
    // Syntax, and a key or value of the wrong YAML kind (a list where a name belongs).
    throw IoError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML for a cluster config: " + e.msg);
  }
}

}  // namespace tcap
