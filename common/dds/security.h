#pragma once
/// @file DDS Security (OMG DDS Security 1.1 with Cyclone's builtin plugins: PKI-DH
/// authentication, signed-permissions access control, AES-GCM cryptography) for one
/// participant: the node's files, checked before Cyclone sees them, and the participant
/// QoS properties that turn the plugins on. `tcap security init`
/// (orchestration/security) writes the files.

#include <string>
#include <string_view>

#include "common/dds/qos.h"

namespace tcap::dds {

/// The file names of one node's folder, as `tcap security init` writes them.
namespace security_files {
inline constexpr std::string_view kIdentityCa = "identity_ca.pem";        ///< CA of every identity
inline constexpr std::string_view kCertificate = "identity.pem";          ///< this node's certificate
inline constexpr std::string_view kPrivateKey = "identity_key.pem";       ///< this node's private key
inline constexpr std::string_view kPermissionsCa = "permissions_ca.pem";  ///< signer of the documents
inline constexpr std::string_view kGovernance = "governance.p7s";         ///< the domain's rules, signed
inline constexpr std::string_view kPermissions = "permissions.p7s";       ///< this node's grant, signed
}  // namespace security_files

/// One node's security files (absolute or relative paths).
struct SecurityFiles {
  std::string identity_ca;
  std::string certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

/// The files of the node folder `dir` (security_files names), each checked to exist and,
/// for the two signed documents, to carry a valid S/MIME signature by the permissions CA.
/// @throws DdsError naming the file and the fix: a missing file, or a document whose
/// signature does not verify (changed after signing, or signed by another CA).
SecurityFiles LoadSecurityFiles(const std::string& dir);

/// Checks that `document` (an S/MIME file) is signed by the certificate in `ca_file` and
/// returns the signed text.
/// @throws DdsError naming `document` when it cannot be read or the signature fails.
std::string VerifySignedDocument(const std::string& document, const std::string& ca_file);

/// The folder Cyclone's security plugins are loaded from: TCAP_DDS_SECURITY_PLUGINS when
/// set, else the folder the build found them in (Debian keeps them off the library path).
std::string SecurityPluginDir();

/// Sets the DDS Security participant properties (plugin libraries and the node's files,
/// as `file:` URIs) on `qos`.
void AddSecurityProperties(const SecurityFiles& files, Qos* qos);

}  // namespace tcap::dds
