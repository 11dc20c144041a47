#include "orchestration/cluster/cluster_render.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "orchestration/cluster/cluster_run.h"

namespace tcap {
namespace {

constexpr const char* kBin = "/opt/tcap/bin";
constexpr const char* kOut = "/data/out";
constexpr const char* kData = "/data/in";  ///< replay sources and calibration, mounted read-only
constexpr const char* kModels = "/opt/tcap/models";  ///< the edge image's detector networks (Dockerfile.edge)
constexpr const char* kThree = "/opt/tcap/three";    ///< the fusion image's three.js (Dockerfile.fusion)
/// Where each node's DDS Security folder is mounted: kSecurity/<node>.
constexpr const char* kSecurity = "/etc/tcap/security";
/// Metrics: fusion listens on every interface of its container or host, so scrapes must
/// present the token (a compose secret or a Kubernetes Secret, never in the file itself).
constexpr const char* kMetricsAddress = "0.0.0.0:9464";
constexpr const char* kComposeToken = "/run/secrets/metrics_token";
constexpr const char* kKubeTokenDir = "/etc/tcap/metrics";
constexpr const char* kKubeToken = "/etc/tcap/metrics/token";

/// The nodes' command lines inside containers: unicast DDS between the given peers, edges
/// that take the rig's start time from TCAP_START_NS (containers share no start signal;
/// unset, each edge starts when it finds fusion), the images' models and three.js, the
/// security folders and the metrics token at their mount points.
std::vector<ProcessSpec> ContainerProcesses(ClusterConfig config, const std::vector<std::string>& peers,
                                            const std::string& token_file) {
  config.dds_config = "lan-unicast";
  config.dds_peers = peers;
  if (!config.metrics.empty()) {
    config.metrics = kMetricsAddress;
    config.metrics_token_file = token_file;
  }
  if (!config.security.empty()) config.security = kSecurity;
  config.detectors.models = kModels;
  ClusterRunArgs args;
  args.bin_dir = kBin;
  args.out = kOut;
  std::vector<ProcessSpec> nodes = ClusterProcesses(config, args, 0);
  for (ProcessSpec& node : nodes) {
    const auto start = std::find(node.argv.begin(), node.argv.end(), "--start-at-ns");
    if (start != node.argv.end()) node.argv.erase(start, start + 2);
  }
  // The build's default three.js folder is not in the image.
  if (!config.viewer.empty()) nodes.front().argv.insert(nodes.front().argv.end(), {"--viewer-three", kThree});
  return nodes;
}

std::string Image(const ClusterConfig& c, const std::string& role) { return c.image + "-" + role + ":latest"; }

/// A one-line list of strings, each quoted so that "30" or "0" stays a string (compose
/// and Kubernetes want string arguments).
YAML::Emitter& FlowSeq(YAML::Emitter& e, const std::vector<std::string>& items) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const auto& item : items) e << YAML::DoubleQuoted << item;
  return e << YAML::EndSeq;
}

/// Prometheus' scrape config for fusion, with the token as basic-auth password.
std::string PrometheusConfig() {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "scrape_configs" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "job_name" << YAML::Value << "tcap";
  e << YAML::Key << "scrape_interval" << YAML::Value << "1s";
  e << YAML::Key << "basic_auth" << YAML::Value << YAML::BeginMap << YAML::Key << "username" << YAML::Value << "tcap"
    << YAML::Key << "password_file" << YAML::Value << kComposeToken << YAML::EndMap;
  e << YAML::Key << "static_configs" << YAML::Value << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "targets"
    << YAML::Value;
  FlowSeq(e, {"fusion:9464"});
  e << YAML::EndMap << YAML::EndSeq << YAML::EndMap << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void ComposeService(YAML::Emitter& e, const ClusterConfig& c, const std::string& service, const ProcessSpec& node,
                    bool fusion) {
  e << YAML::Key << service << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "image" << YAML::Value << Image(c, fusion ? "fusion" : "edge");
  // The entrypoint names the binary: a synthetic rig runs the images' simulation nodes.
  e << YAML::Key << "entrypoint" << YAML::Value;
  FlowSeq(e, {node.argv.front()});
  e << YAML::Key << "command" << YAML::Value;
  FlowSeq(e, {node.argv.begin() + 1, node.argv.end()});
  e << YAML::Key << "volumes" << YAML::Value << YAML::BeginSeq << std::string("tcap-out:") + kOut;
  if (!c.SyntheticWorld()) e << std::string("./data:") + kData + ":ro";
  if (!c.security.empty())
    e << (std::filesystem::path(c.security) / node.name).string() + ":" + kSecurity + "/" + node.name + ":ro";
  e << YAML::EndSeq;
  if (fusion && !c.metrics.empty()) {
    e << YAML::Key << "secrets" << YAML::Value;
    FlowSeq(e, {"metrics_token"});
  }
  if (!fusion) {
    e << YAML::Key << "environment" << YAML::Value;
    FlowSeq(e, {"TCAP_START_NS"});
    e << YAML::Key << "depends_on" << YAML::Value;
    FlowSeq(e, {"fusion"});
  }
  e << YAML::Key << "restart" << YAML::Value << "on-failure" << YAML::EndMap;
}

/// Prometheus from the image built of Debian's package (docker/Dockerfile.prometheus).
void ComposePrometheus(YAML::Emitter& e, const ClusterConfig& c) {
  e << YAML::Key << "prometheus" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "image" << YAML::Value << Image(c, "prometheus");
  e << YAML::Key << "command" << YAML::Value;
  FlowSeq(e, {"--config.file=/etc/prometheus/prometheus.yml"});
  e << YAML::Key << "configs" << YAML::Value << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "source"
    << YAML::Value << "prometheus" << YAML::Key << "target" << YAML::Value << "/etc/prometheus/prometheus.yml"
    << YAML::EndMap << YAML::EndSeq;
  e << YAML::Key << "secrets" << YAML::Value;
  FlowSeq(e, {"metrics_token"});
  // Prometheus' own UI has no authentication: this host only.
  e << YAML::Key << "ports" << YAML::Value;
  FlowSeq(e, {"127.0.0.1:9090:9090"});
  e << YAML::Key << "depends_on" << YAML::Value;
  FlowSeq(e, {"fusion"});
  e << YAML::EndMap;
}

}  // namespace

std::string RenderCompose(const ClusterConfig& c) {
  std::vector<std::string> services = {"fusion"};
  for (const auto& cam : c.cameras) services.push_back("edge-" + cam.id);
  const std::vector<ProcessSpec> nodes = ContainerProcesses(c, services, kComposeToken);
  YAML::Emitter e;
  e << YAML::Comment("Generated by `tcap cluster render --compose` from the cluster config '" + c.name + "'.")
    << YAML::Newline
    << YAML::Comment("Do not edit: change the config and render again (a test checks the two agree).") << YAML::Newline;
  if (!c.metrics.empty())
    e << YAML::Comment("The metrics token: `openssl rand -hex 32 > secrets/metrics_token` next to this file.")
      << YAML::Newline;
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << "tcap-" + c.name;
  e << YAML::Key << "services" << YAML::Value << YAML::BeginMap;
  for (size_t i = 0; i < nodes.size(); ++i) ComposeService(e, c, services[i], nodes[i], i == 0);
  if (!c.metrics.empty()) ComposePrometheus(e, c);
  e << YAML::EndMap;
  if (!c.metrics.empty()) {
    e << YAML::Key << "configs" << YAML::Value << YAML::BeginMap << YAML::Key << "prometheus" << YAML::Value
      << YAML::BeginMap << YAML::Key << "content" << YAML::Value << YAML::Literal << PrometheusConfig()
      << YAML::EndMap << YAML::EndMap;
    e << YAML::Key << "secrets" << YAML::Value << YAML::BeginMap << YAML::Key << "metrics_token" << YAML::Value
      << YAML::BeginMap << YAML::Key << "file" << YAML::Value << "./secrets/metrics_token" << YAML::EndMap
      << YAML::EndMap;
  }
  e << YAML::Key << "volumes" << YAML::Value << YAML::BeginMap << YAML::Key << "tcap-out" << YAML::Value
    << YAML::Flow << YAML::BeginMap << YAML::EndMap << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

namespace {

/// The Secret names the manifests mount; the user creates them (the header says how).
std::string SecuritySecret(const ClusterConfig& c, const std::string& node) {
  return "tcap-" + c.name + "-security-" + node;
}
std::string MetricsSecret(const ClusterConfig& c) { return "tcap-" + c.name + "-metrics-token"; }

/// The pod's volumes and the container's mounts: outputs, and the secrets it reads.
void KubeVolumes(YAML::Emitter& e, const ClusterConfig& c, const ProcessSpec& node, bool fusion, bool mounts) {
  e << YAML::Key << (mounts ? "volumeMounts" : "volumes") << YAML::Value << YAML::BeginSeq;
  auto item = [&](const std::string& name, const std::string& path, const std::string& secret) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name;
    if (mounts) {
      e << YAML::Key << "mountPath" << YAML::Value << path;
      if (!secret.empty()) e << YAML::Key << "readOnly" << YAML::Value << true;
    } else if (secret.empty()) {
      e << YAML::Key << "hostPath" << YAML::Value << YAML::BeginMap << YAML::Key << "path" << YAML::Value
        << "/var/lib/tcap/" + c.name << YAML::Key << "type" << YAML::Value << "DirectoryOrCreate" << YAML::EndMap;
    } else {
      // 0440 (decimal 288) with the pod's fsGroup: the non-root user reads its key.
      e << YAML::Key << "secret" << YAML::Value << YAML::BeginMap << YAML::Key << "secretName" << YAML::Value << secret
        << YAML::Key << "defaultMode" << YAML::Value << 288 << YAML::EndMap;
    }
    e << YAML::EndMap;
  };
  item("out", kOut, "");
  if (!c.security.empty()) item("security", std::string(kSecurity) + "/" + node.name, SecuritySecret(c, node.name));
  if (fusion && !c.metrics.empty()) item("metrics-token", kKubeTokenDir, MetricsSecret(c));
  e << YAML::EndSeq;
}

void KubeDeployment(YAML::Emitter& e, const ClusterConfig& c, const ProcessSpec& node, const std::string& host,
                    bool fusion) {
  const std::string name = "tcap-" + c.name + "-" + node.name;
  auto labels = [&](bool with_cluster) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "app" << YAML::Value << name;
    if (with_cluster) e << YAML::Key << "cluster" << YAML::Value << c.name;
    e << YAML::EndMap;
  };
  e << YAML::BeginDoc << YAML::BeginMap << YAML::Key << "apiVersion" << YAML::Value << "apps/v1" << YAML::Key << "kind"
    << YAML::Value << "Deployment";
  e << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name
    << YAML::Key << "labels" << YAML::Value;
  labels(true);
  e << YAML::EndMap << YAML::Key << "spec" << YAML::Value << YAML::BeginMap << YAML::Key << "replicas" << YAML::Value
    << 1 << YAML::Key << "selector" << YAML::Value << YAML::BeginMap << YAML::Key << "matchLabels" << YAML::Value;
  labels(false);
  e << YAML::EndMap << YAML::Key << "template" << YAML::Value << YAML::BeginMap << YAML::Key << "metadata"
    << YAML::Value << YAML::BeginMap << YAML::Key << "labels" << YAML::Value;
  labels(true);
  e << YAML::EndMap << YAML::Key << "spec" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "hostNetwork" << YAML::Value << true;
  e << YAML::Key << "nodeSelector" << YAML::Value << YAML::BeginMap << YAML::Key << "kubernetes.io/hostname"
    << YAML::Value << host << YAML::EndMap;
  e << YAML::Key << "securityContext" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "runAsNonRoot"
    << YAML::Value << true << YAML::Key << "runAsUser" << YAML::Value << 10001 << YAML::Key << "fsGroup"
    << YAML::Value << 10001 << YAML::EndMap;
  e << YAML::Key << "containers" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << node.name;
  e << YAML::Key << "image" << YAML::Value << Image(c, fusion ? "fusion" : "edge");
  e << YAML::Key << "command" << YAML::Value;
  FlowSeq(e, node.argv);
  if (!fusion) {
    // TCAP_START_NS from the optional ConfigMap tcap-<name>-start (key start_ns).
    e << YAML::Key << "env" << YAML::Value << YAML::BeginSeq << YAML::Flow << YAML::BeginMap << YAML::Key << "name"
      << YAML::Value << "TCAP_START_NS" << YAML::Key << "valueFrom" << YAML::Value << YAML::BeginMap << YAML::Key
      << "configMapKeyRef" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value
      << "tcap-" + c.name + "-start" << YAML::Key << "key" << YAML::Value << "start_ns" << YAML::Key << "optional"
      << YAML::Value << true << YAML::EndMap << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
  }
  KubeVolumes(e, c, node, fusion, true);
  e << YAML::EndMap << YAML::EndSeq;
  KubeVolumes(e, c, node, fusion, false);
  e << YAML::EndMap << YAML::EndMap << YAML::EndMap << YAML::EndMap;
}

void KubeMetricsService(YAML::Emitter& e, const ClusterConfig& c) {
  e << YAML::BeginDoc << YAML::BeginMap << YAML::Key << "apiVersion" << YAML::Value << "v1" << YAML::Key << "kind"
    << YAML::Value << "Service";
  e << YAML::Key << "metadata" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
    << "tcap-" + c.name + "-metrics" << YAML::EndMap;
  e << YAML::Key << "spec" << YAML::Value << YAML::BeginMap << YAML::Key << "selector" << YAML::Value << YAML::Flow
    << YAML::BeginMap << YAML::Key << "app" << YAML::Value << "tcap-" + c.name + "-fusion" << YAML::EndMap;
  e << YAML::Key << "ports" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "name"
    << YAML::Value << "metrics" << YAML::Key << "port" << YAML::Value << 9464 << YAML::Key << "targetPort"
    << YAML::Value << 9464 << YAML::EndMap << YAML::EndSeq;
  e << YAML::EndMap << YAML::EndMap;
}

}  // namespace

std::string RenderKubernetes(const ClusterConfig& c) {
  std::vector<std::string> hosts = {c.fusion_host};
  for (const auto& cam : c.cameras)
    if (std::find(hosts.begin(), hosts.end(), cam.host) == hosts.end()) hosts.push_back(cam.host);
  const std::vector<ProcessSpec> nodes = ContainerProcesses(c, hosts, kKubeToken);
  YAML::Emitter e;
  e << YAML::Comment("Generated by `tcap cluster render --kubernetes` from the cluster config '" + c.name + "'.")
    << YAML::Newline << YAML::Comment("Host networking: DDS peers are the hosts themselves.") << YAML::Newline
    << YAML::Comment("The edges start at the ConfigMap tcap-" + c.name +
                     "-start's start_ns (ns since the epoch; absent: each when it finds fusion).")
    << YAML::Newline;
  if (!c.metrics.empty())
    e << YAML::Comment("Metrics token: kubectl create secret generic " + MetricsSecret(c) + " --from-file=token=FILE")
      << YAML::Newline;
  if (!c.security.empty())
    e << YAML::Comment("DDS Security, per node: kubectl create secret generic " + SecuritySecret(c, "NODE") +
                       " --from-file=DIR/NODE (tcap security init's folder)")
      << YAML::Newline;
  for (size_t i = 0; i < nodes.size(); ++i)
    KubeDeployment(e, c, nodes[i], i == 0 ? c.fusion_host : c.cameras[i - 1].host, i == 0);
  if (!c.metrics.empty()) KubeMetricsService(e, c);
  return std::string(e.c_str()) + "\n";
}

}  // namespace tcap
