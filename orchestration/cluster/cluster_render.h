#pragma once
/// @file `tcap cluster render`: deployment files generated from the cluster config, so a
/// compose file or a Kubernetes manifest never drifts from the rig it deploys.

#include <string>

#include "orchestration/cluster/cluster_config.h"

namespace tcap {

/// A docker compose file: one service per node (images `<image>-fusion`, `<image>-edge`
/// built from docker/), DDS over unicast between the services (compose networks do not
/// carry multicast), outputs in the `tcap-out` volume, plus Prometheus scraping fusion.
std::string RenderCompose(const ClusterConfig& config);

/// Kubernetes manifests: a Deployment per node, pinned to the configured host through
/// kubernetes.io/hostname, host networking for DDS, and a Service for fusion's metrics.
std::string RenderKubernetes(const ClusterConfig& config);

}  // namespace tcap
