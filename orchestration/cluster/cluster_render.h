#pragma once
/// @file `tcap cluster render`: deployment files generated from the cluster config, so a
/// compose file or a Kubernetes manifest never drifts from the rig it deploys. Everything is
/// written by yaml-cpp's emitter (values are quoted as YAML needs, never pasted). Fusion's
/// metrics listen on 0.0.0.0:9464 inside the deployment and require a token (a compose
/// secret ./secrets/metrics_token, or the Kubernetes Secret tcap-<name>-metrics-token);
/// with `security:` every node mounts its DDS Security folder at /etc/tcap/security/<node>.

#include <string>

#include "orchestration/cluster/cluster_config.h"

namespace tcap {

/// A docker compose file: one service per node (images `<image>-fusion`, `<image>-edge`
/// built from docker/), DDS over unicast between the services (compose networks do not
/// carry multicast), outputs in the `tcap-out` volume, plus Prometheus scraping fusion
/// with the token (its UI published on the host's loopback only); with `security:` each
/// service mounts SECURITY/<node> read-only.
std::string RenderCompose(const ClusterConfig& config);

/// Kubernetes manifests: a Deployment per node, pinned to the configured host through
/// kubernetes.io/hostname, host networking for DDS, and a Service for fusion's metrics; the
/// metrics token and, with `security:`, each node's folder come from Secrets the header
/// comment says how to create (tcap-<name>-security-<node>).
std::string RenderKubernetes(const ClusterConfig& config);

}  // namespace tcap
