#pragma once
/// @file The DDS Security documents of a rig (OMG DDS Security 1.1, sections 9.4.1.2 and
/// 9.4.1.3): the governance (every topic access-controlled, discovery, liveliness and data
/// encrypted with AES-GCM, no unauthenticated participant) and one permissions grant per
/// node, least privilege by role.

#include <string>
#include <vector>

#include "orchestration/cluster/cluster_config.h"

namespace tcap::security {

/// What one node may do on the rig's domain.
struct NodeGrant {
  std::string node;                     ///< "fusion", "edge-<camera>" or "monitor"
  std::vector<std::string> publish;     ///< topic names it may write
  std::vector<std::string> subscribe;   ///< topic names it may read
};

/// The grants of a rig: fusion reads every camera's detections and parts and writes the
/// skeletons and masks; each edge writes its detections, parts, calibration and health and
/// reads skeletons and masks (and health, where paced edges learn fusion's progress); the
/// monitor reads health only. Node names are those of the cluster's processes.
std::vector<NodeGrant> RigGrants(const ClusterConfig& config);

/// The governance document for `domain`.
std::string GovernanceXml(int domain);

/// The permissions document of `grant` for `subject` (SubjectName, pki.h) on `domain`,
/// valid from `not_before` to `not_after` (UTC, "YYYY-MM-DDThh:mm:ss"); anything not
/// allowed is denied.
std::string PermissionsXml(const NodeGrant& grant, const std::string& subject, int domain,
                           const std::string& not_before, const std::string& not_after);

}  // namespace tcap::security
