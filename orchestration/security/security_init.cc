#include "orchestration/security/security_init.h"

#include <chrono>
#include <filesystem>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "common/dds/security.h"
#include "common/io/io_error.h"

namespace tcap::security {
namespace {

namespace fs = std::filesystem;

void WriteFile(const fs::path& path, const std::string& text, bool secret) {
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text) || !out.flush()) throw IoError(path.string() + ": cannot write the file");
  }
  std::error_code ec;
  fs::permissions(path, secret ? fs::perms::owner_read | fs::perms::owner_write
                               : fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                                     fs::perms::others_read,
                  ec);
  if (ec) throw IoError(path.string() + ": cannot set its permissions: " + ec.message());
}

// UTC "YYYY-MM-DDThh:mm:ss", `days` from now, as permissions' validity elements want it.
std::string XmlDate(int days) {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now() + std::chrono::hours(24) * days);
  return fmt::format("{:%Y-%m-%dT%H:%M:%S}", fmt::gmtime(t));
}

void CheckNodeName(const std::string& node) {
  static const std::regex kToken(R"([A-Za-z0-9][A-Za-z0-9._-]{0,62})");
  if (!std::regex_match(node, kToken))
    throw std::invalid_argument("node name '" + node + "' is not a plain token (letters, digits, '.', '_', '-')");
}

}  // namespace

void WriteRigSecurity(const std::vector<NodeGrant>& grants, int domain, const std::string& out_dir,
                      const PkiOptions& options, bool replace) {
  options.Validate();
  for (const NodeGrant& g : grants) CheckNodeName(g.node);
  const fs::path out(out_dir), ca_dir = out / kCaDir;
  if (fs::exists(ca_dir / kCaKey) && !replace)
    throw IoError(out_dir + ": already holds a CA (" + (ca_dir / kCaKey).string() +
                  "); nodes secured with it would be locked out: use a new folder, or --force to replace it");
  std::error_code ec;
  fs::create_directories(ca_dir, ec);
  if (ec) throw IoError(ca_dir.string() + ": cannot create the folder: " + ec.message());

  const KeyAndCertificate ca = MakeAuthority("tcap rig CA", options);
  const std::string ca_pem = CertificatePem(*ca.certificate);
  WriteFile(ca_dir / kCaCertificate, ca_pem, false);
  WriteFile(ca_dir / kCaKey, PrivateKeyPem(*ca.key), true);
  const std::string governance = SignSmime(GovernanceXml(domain), ca);
  const std::string not_before = XmlDate(-1), not_after = XmlDate(options.valid_days);
  namespace n = dds::security_files;
  for (const NodeGrant& grant : grants) {
    const fs::path dir = out / grant.node;
    fs::create_directories(dir, ec);
    if (ec) throw IoError(dir.string() + ": cannot create the folder: " + ec.message());
    const KeyAndCertificate id = MakeIdentity(ca, grant.node, options);
    WriteFile(dir / n::kIdentityCa, ca_pem, false);
    WriteFile(dir / n::kPermissionsCa, ca_pem, false);
    WriteFile(dir / n::kCertificate, CertificatePem(*id.certificate), false);
    WriteFile(dir / n::kPrivateKey, PrivateKeyPem(*id.key), true);
    WriteFile(dir / n::kGovernance, governance, false);
    const std::string permissions =
        PermissionsXml(grant, SubjectName(grant.node, options), domain, not_before, not_after);
    WriteFile(dir / n::kPermissions, SignSmime(permissions, ca), false);
  }
}

std::vector<std::string> InitRigSecurity(const std::string& config_path, const std::string& out_dir,
                                         const PkiOptions& options, bool replace) {
  const ClusterConfig config = LoadClusterConfig(config_path);
  const std::vector<NodeGrant> grants = RigGrants(config);
  WriteRigSecurity(grants, config.dds_domain, out_dir, options, replace);
  std::vector<std::string> nodes;
  for (const NodeGrant& g : grants) nodes.push_back(g.node);
  return nodes;
}

}  // namespace tcap::security
