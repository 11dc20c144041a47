#include "common/dds/security.h"

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <cstdlib>
#include <filesystem>

#include "common/dds/error.h"
#include "common/dds/openssl_util.h"

namespace tcap::dds {
namespace {

constexpr std::string_view kCall = "tcap::dds::LoadSecurityFiles";

using BioPtr = OpenSslPtr<BIO, BIO_free>;
using X509Ptr = OpenSslPtr<X509, X509_free>;
using StorePtr = OpenSslPtr<X509_STORE, X509_STORE_free>;
using Pkcs7Ptr = OpenSslPtr<PKCS7, PKCS7_free>;

std::string Required(const std::filesystem::path& dir, std::string_view name) {
  const std::filesystem::path p = dir / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    throw DdsError(kCall, "security file '" + p.string() + "'",
                   "missing: run `tcap security init --config RIG.yaml --out DIR` and give the node DIR/<node>");
  return p.string();
}

}  // namespace

std::string VerifySignedDocument(const std::string& document, const std::string& ca_file) {
  const std::string what = "signed document '" + document + "'";
  BioPtr ca_in(BIO_new_file(ca_file.c_str(), "r"));
  X509Ptr ca(ca_in ? PEM_read_bio_X509(ca_in.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!ca) throw DdsError(kCall, "CA certificate '" + ca_file + "'", "cannot be read as PEM: " + OpenSslErrors());
  BioPtr in(BIO_new_file(document.c_str(), "r"));
  if (!in) throw DdsError(kCall, what, "cannot be opened");
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content));
  BioPtr content_owner(content);
  if (!p7) throw DdsError(kCall, what, "is not an S/MIME (PKCS#7) document: " + OpenSslErrors());
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    throw DdsError(kCall, what,
                   "its signature does not verify against '" + ca_file + "' (" + OpenSslErrors() +
                       "): the file was changed after signing or signed by another CA; run `tcap security init` again");
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(size));
}

SecurityFiles LoadSecurityFiles(const std::string& dir) {
  namespace n = security_files;
  const std::filesystem::path d(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(d, ec))
    throw DdsError(kCall, "security folder '" + dir + "'",
                   "is not a folder: give a node folder written by `tcap security init` (DIR/<node>)");
  SecurityFiles f{Required(d, n::kIdentityCa),    Required(d, n::kCertificate), Required(d, n::kPrivateKey),
                  Required(d, n::kPermissionsCa), Required(d, n::kGovernance),  Required(d, n::kPermissions)};
  VerifySignedDocument(f.governance, f.permissions_ca);
  VerifySignedDocument(f.permissions, f.permissions_ca);
  return f;
}

std::string SecurityPluginDir() {
  if (const char* env = std::getenv("TCAP_DDS_SECURITY_PLUGINS"); env != nullptr && *env != '\0') return env;
  return TCAP_DDS_SECURITY_PLUGIN_DIR;
}

void AddSecurityProperties(const SecurityFiles& files, Qos* qos) {
  const std::string plugins = SecurityPluginDir() + "/";
  auto file_uri = [](const std::string& path) { return "file:" + std::filesystem::absolute(path).string(); };
  dds_qos_t* q = qos->get();
  dds_qset_prop(q, "dds.sec.auth.library.path", (plugins + "libdds_security_auth.so").c_str());
  dds_qset_prop(q, "dds.sec.auth.library.init", "init_authentication");
  dds_qset_prop(q, "dds.sec.auth.library.finalize", "finalize_authentication");
  dds_qset_prop(q, "dds.sec.crypto.library.path", (plugins + "libdds_security_crypto.so").c_str());
  dds_qset_prop(q, "dds.sec.crypto.library.init", "init_crypto");
  dds_qset_prop(q, "dds.sec.crypto.library.finalize", "finalize_crypto");
  dds_qset_prop(q, "dds.sec.access.library.path", (plugins + "libdds_security_ac.so").c_str());
  dds_qset_prop(q, "dds.sec.access.library.init", "init_access_control");
  dds_qset_prop(q, "dds.sec.access.library.finalize", "finalize_access_control");
  dds_qset_prop(q, "dds.sec.auth.identity_ca", file_uri(files.identity_ca).c_str());
  dds_qset_prop(q, "dds.sec.auth.identity_certificate", file_uri(files.certificate).c_str());
  dds_qset_prop(q, "dds.sec.auth.private_key", file_uri(files.private_key).c_str());
  dds_qset_prop(q, "dds.sec.access.permissions_ca", file_uri(files.permissions_ca).c_str());
  dds_qset_prop(q, "dds.sec.access.governance", file_uri(files.governance).c_str());
  dds_qset_prop(q, "dds.sec.access.permissions", file_uri(files.permissions).c_str());
}

}  // namespace tcap::dds
