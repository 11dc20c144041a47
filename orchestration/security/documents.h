#pragma once
/// @file The DDS Security documents of a rig (OMG DDS Security 1.1, sections 9.4.1.2 and
/// 9.4.1.3): the governance (every topic access-controlled, discovery, liveliness and data
/// encrypted with AES-GCM, no unauthenticated participant) and one permissions grant per
/// node, least privilege by role and camera.

#include <string>
#include <vector>

#include "orchestration/cluster/cluster_config.h"

namespace tcap::security {

/// Topics a node may write or read, and the partitions it may do so in.
struct TopicGrant {
  std::vector<std::string> topics;      ///< topic names
  /// Partitions the topics are allowed in; empty: the default partition only.
  std::vector<std::string> partitions;
};

/// What one node may do on the rig's domain.
struct NodeGrant {
  std::string node;                  ///< "fusion", "edge-<camera>" or "monitor"
  std::vector<TopicGrant> publish;   ///< what it may write
  std::vector<TopicGrant> subscribe; ///< what it may read
};

/// The grants of a rig, per camera where data is a camera's (dds::CameraPartition): each
/// edge writes its detections, parts and calibration, and reads its masks, in its own
/// camera's partition only; it writes health and reads skeletons (and health, where paced
/// edges learn fusion's progress) in the default partition. Fusion reads detections and
/// parts and writes masks in every camera's partition (the pattern "camera_*": its
/// calibration may have cameras the config does not list), and writes skeletons and health
/// and reads health. The monitor reads health only. Node
/// names are those of the cluster's processes.
std::vector<NodeGrant> RigGrants(const ClusterConfig& config);

/// The governance document for `domain`.
std::string GovernanceXml(int domain);

/// The permissions document of `grant` for `subject` (SubjectName, pki.h) on `domain`,
/// valid from `not_before` to `not_after` (UTC, "YYYY-MM-DDThh:mm:ss"); anything not
/// allowed is denied.
std::string PermissionsXml(const NodeGrant& grant, const std::string& subject, int domain,
                           const std::string& not_before, const std::string& not_after);

}  // namespace tcap::security
