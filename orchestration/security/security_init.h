#pragma once
/// @file `tcap security init`: the files that secure a rig's DDS traffic. The output
/// folder holds ca/ (the CA's certificate and private key: keep the key off the nodes) and
/// one folder per node with what that node's participant loads (common/dds/security.h):
/// the CA certificate as identity and permissions CA, its identity certificate and key,
/// the signed governance and its signed permissions.

#include <string>
#include <vector>

#include "orchestration/security/documents.h"
#include "orchestration/security/pki.h"

namespace tcap::security {

/// The CA's folder under the output folder, and its files.
inline constexpr const char* kCaDir = "ca";
inline constexpr const char* kCaCertificate = "ca.pem";
inline constexpr const char* kCaKey = "ca_key.pem";

/// Writes a new CA and the node folders of `grants` for `domain` under `out_dir`
/// (created). Private keys are written readable by the owner only.
/// @throws IoError naming the folder when it already holds a CA (a second init would
/// orphan the nodes of the first; pass `replace` to overwrite) or a file cannot be written;
/// std::invalid_argument for bad options or a node name that is not a plain token.
void WriteRigSecurity(const std::vector<NodeGrant>& grants, int domain, const std::string& out_dir,
                      const PkiOptions& options = {}, bool replace = false);

/// WriteRigSecurity for the nodes of the cluster config at `config_path` (RigGrants) on
/// its DDS domain. Returns the node names written.
/// @throws IoError for a bad config, as LoadClusterConfig, and as WriteRigSecurity.
std::vector<std::string> InitRigSecurity(const std::string& config_path, const std::string& out_dir,
                                         const PkiOptions& options = {}, bool replace = false);

}  // namespace tcap::security
